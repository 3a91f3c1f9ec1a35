#include "AcresWheelGround.h"
#include "AcresWheelGroundFast.h"

#include "AcresFileIO.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace Acres
{
bool ResolveEngineGroundOptions(const FVehicleConfig& Config, const FEngineGroundOptions& Given, FGroundOptions& Out,
                                std::string& Error)
{
    FGroundOptions R = Out;
    if (Given.Surface)
    {
        const std::optional<FSurfaceChoice> Choice = SurfaceChoiceForName(Config, *Given.Surface, Error);
        if (!Choice)
            return false;
        R.Choice = *Choice;
    }
    if (Given.SoilClass)
    {
        if (*Given.SoilClass != "auto" && !FindSoilClass(*Given.SoilClass))
        {
            Error = "-VehicleSoilClass=" + *Given.SoilClass + ": valid: auto, " + SoilClassIdList();
            return false;
        }
        R.OptionClass = *Given.SoilClass;
    }
    if (Given.SoilTexture)
    {
        R.OptionTexture = ParseSoilTexture(*Given.SoilTexture);
        if (!R.OptionTexture)
        {
            Error = "-VehicleSoilTexture=" + *Given.SoilTexture + ": valid: fine, medium, coarse";
            return false;
        }
    }
    Out = R;
    return true;
}

FSurfaceSource FMapFiles::Source() const
{
    FSurfaceSource S;
    if (bHasPolygons)
        S.Polygons = &Polygons;
    else if (bHasSurvey)
        S.SurveyGrid = &SurveyGrid;
    else if (bHasRoadMask)
        S.RoadMask = &RoadMask;
    return S;
}

bool LoadMapFiles(const std::string& Folder, FMapFiles& Out, std::vector<std::string>& Errors)
{
    const size_t Before = Errors.size();
    namespace fs = std::filesystem;
    const fs::path Dir(Folder);
    if (!fs::is_directory(Dir))
    {
        Errors.push_back(Folder + ": no such map folder");
        return false;
    }
    std::string Error;
    if (fs::exists(Dir / "surface_polygons.json"))
        Out.bHasPolygons = Out.Polygons.Load((Dir / "surface_polygons.json").string(), Errors);
    else if (fs::exists(Dir / "surfaces.u8"))
    {
        Out.bHasSurvey = Out.SurveyGrid.Load((Dir / "surfaces.u8").string(), Error);
        if (!Out.bHasSurvey)
            Errors.push_back(Error);
        std::array<bool, 256> Codes{};
        for (int K = 0; K < SurfaceClassCount; ++K)
            Codes[static_cast<size_t>(K)] = true;
        if (const auto Bad = Out.bHasSurvey ? Out.SurveyGrid.FirstCellNotIn(Codes) : std::nullopt)
        {
            Errors.push_back((Dir / "surfaces.u8").string() + ": " + Out.SurveyGrid.CellName(*Bad) + " has code " +
                             std::to_string(Out.SurveyGrid.ValueAtIndex(*Bad)) + ": the surface codes are 0 .. " +
                             std::to_string(SurfaceClassCount - 1) + " (field, asphalt, concrete, gravel, dirt, "
                             "grass_lane, grass)");
            Out.bHasSurvey = false;
        }
    }
    else if (fs::exists(Dir / "road_mask.u8"))
    {
        Out.bHasRoadMask = Out.RoadMask.Load((Dir / "road_mask.u8").string(), Error);
        if (!Out.bHasRoadMask)
            Errors.push_back(Error);
    }
    if (fs::exists(Dir / "soil_units.u8"))
    {
        if (!Out.SoilUnits.Grid.Load((Dir / "soil_units.u8").string(), Error))
            Errors.push_back(Error);
        const auto Json = ReadWholeFile((Dir / "soils.json").string(), Error);
        if (!Json)
            Errors.push_back(Error + " (soil_units.u8 needs soils.json beside it)");
        else if (Out.SoilUnits.Parse(*Json, (Dir / "soils.json").string(), Errors) && !Out.SoilUnits.Grid.Empty())
        {
            std::array<bool, 256> Codes{};
            Codes[255] = true; // outside the survey
            for (const FSoilUnit& U : Out.SoilUnits.Units)
                Codes[static_cast<size_t>(U.Id)] = true;
            if (const auto Bad = Out.SoilUnits.Grid.FirstCellNotIn(Codes))
                Errors.push_back((Dir / "soil_units.u8").string() + ": " + Out.SoilUnits.Grid.CellName(*Bad) +
                                 " has unit " + std::to_string(Out.SoilUnits.Grid.ValueAtIndex(*Bad)) +
                                 ": not a unit of soils.json (255 is outside the survey)");
        }
    }
    return Errors.size() == Before;
}

bool UsesLegacySoil(const FSoilConfig& Soil, const std::string& OptionClass)
{
    return !Soil.bHasClass && OptionClass.empty();
}

FSoilSelectionContext MakeSoilSelection(const FVehicleConfig& Config, const FMapFiles& Map,
                                        const FGroundOptions& Options)
{
    FSoilSelectionContext S;
    S.Soil = &Config.Soil;
    S.OptionClass = Options.OptionClass;
    S.OptionTexture = Options.OptionTexture;
    S.Fields = Config.FieldSoils.empty() ? nullptr : &Config.FieldSoils; // no settings: no field look-up per wheel
    S.Map = Map.bHasPolygons ? &Map.Polygons : nullptr;
    S.Units = Map.SoilUnits.Units.empty() ? nullptr : &Map.SoilUnits;
    return S;
}

std::vector<std::string> CheckFieldSoilsOnMap(const FVehicleConfig& Config, const FMapFiles& Map)
{
    std::vector<std::string> Errors;
    if (Config.FieldSoils.empty())
        return Errors;
    std::set<std::string> Ids;
    std::string List;
    if (Map.bHasPolygons)
        for (const FSurfacePolygon& P : Map.Polygons.Polygons())
            if (P.Class == ESurfaceClass::Field && Ids.insert(P.Id).second)
                List += (List.empty() ? "" : ", ") + P.Id;
    const std::string File = Config.SourcePath.empty() ? std::string("the configuration") : Config.SourcePath;
    for (const auto& [Field, Setting] : Config.FieldSoils)
        if (!Ids.count(Field))
            Errors.push_back(File + ": fields." + Field + ": no field of that id on the map" +
                             (Map.bHasPolygons ? " (fields: " + List + ")"
                                               : " (the map has no surface_polygons.json, so no field ids)"));
    return Errors;
}

FGroundContext MakeGroundContext(const FVehicleConfig& Config, const FMapFiles& Map, const FAcresFarmRuntime* Farm,
                                 const FRutMap* OwnRuts, const FGroundOptions& Options)
{
    FGroundContext C;
    C.Config = &Config;
    C.Choice = Options.Choice;
    C.Source = Map.Source();
    C.Soil = MakeSoilSelection(Config, Map, Options);
    C.Farm = Farm;
    C.VehicleRuts = Farm ? nullptr : OwnRuts;
    C.bLegacy = UsesLegacySoil(Config.Soil, Options.OptionClass);
    C.Templates = MappedTemplates(Config);
    return C;
}

FFootprint WheelFootprint(const FPreparedWheel& W, double TravelM)
{
    const double HalfFlat = 0.5 * W.Contact.FlatLengthM;
    const double Front = std::max(0.0, W.ContactLengthM - HalfFlat);
    FFootprint F{HalfFlat + std::abs(TravelM), Front, Front + RutLookAheadM};
    if (W.VxMS < 0.0)
        F = {Front + std::abs(TravelM), HalfFlat, -(HalfFlat + RutLookAheadM)};
    return F;
}

FPoint2 RutReadPoint(double X, double Y, double HeadingRad, const FFootprint& F)
{
    return RutReadPoint(X, Y, FSinCos::Of(HeadingRad), F);
}

FPoint2 RutReadPoint(double X, double Y, const FSinCos& Heading, const FFootprint& F)
{
    return {X + F.RutReadM * Heading.Cos, Y + F.RutReadM * Heading.Sin};
}

namespace
{
// The ground of one wheel; Inputs is the wheel's scratch: the inputs of the soil state it holds (SoilStateAt runs only
// when one of them changed in any bit), its rut hints and the cells its look-ups read (for the next prefetch).
void FillGround(const FGroundContext& Ctx, double X, double Y, double RutX, double RutY, double MaxSinkageM,
                FSoilInputs& Inputs, FWheelGround& G)
{
    // Every field but the soil state is set on every call; the state only when its inputs changed.
    G.Class = nullptr;
    G.Rule = ESoilRule::OutsideGrid;
    G.UndisturbedDensityKgM3 = 0.0;
    G.bTilled = false;
    FGroundSample& S = G.Sample;
    S.Legacy = nullptr;
    S.Friction = 0.9;
    S.Rolling = 0.015;
    S.RutDepthM = 0.0;
    Inputs.UnitCell = -1, Inputs.FarmCell = -1;
    const FVehicleConfig& Config = *Ctx.Config;
    G.Surface = Ctx.Templates[0]
                    ? SampleSurface(Config, Ctx.Templates, Ctx.Choice, Ctx.Source, X, Y, &Inputs.SurfaceBucket)
                    : SampleSurface(Config, MappedTemplates(Config), Ctx.Choice, Ctx.Source, X, Y, &Inputs.SurfaceBucket);
    const FSurfaceTemplate& T = *G.Surface.Template;
    S.SurfaceIndex = T.Index;
    S.MaxSinkageM = MaxSinkageM;
    S.bSteadySlip = Ctx.bLegacy;
    G.bReadsRuts = G.Surface.bMapped;
    const bool bFarm = G.Surface.bMapped && Ctx.Farm;

    if (!T.bDeformable)
    {
        // A hard surface: wetness from standing water only (spec, "Limitations").
        double Wetness = T.Wetness;
        S.WaterDepthM = T.WaterDepthM;
        if (bFarm)
        {
            const FFarmSample F = Ctx.Farm->Sample(X, Y, nullptr, 0.0, &Inputs.FarmCell);
            if (F.bOnFarm)
            {
                Wetness = F.Wetness;
                S.WaterDepthM = F.WaterDepthM;
            }
        }
        S.Model = EGroundModel::Hard;
        S.Friction = Ctx.bLegacy ? T.Friction * LegacyHardWetFactor(Wetness)
                                 : HardSurfaceFriction(T.Friction, T.WetToDryRatio, Wetness);
        S.Rolling = T.Rolling;
        S.Theta = T.Theta;
        Inputs.Class = nullptr; // no soil state held
        return;
    }

    const FRutMap* Ruts = bFarm ? &Ctx.Farm->Ruts() : (G.Surface.bMapped ? Ctx.VehicleRuts : nullptr);
    S.RutDepthM = Ruts ? FRutMapFastAccess::DepthAt(*Ruts, RutX, RutY, Inputs.ReadRuts) : 0.0;
    S.Theta = T.Theta;
    double Wetness = T.Wetness;
    S.WaterDepthM = T.WaterDepthM;
    if (Ctx.bLegacy)
    {
        S.Model = EGroundModel::LegacySoil;
        S.Legacy = &Config.Soil.Legacy;
        if (bFarm)
        {
            // Silt loam for the water; the track's water is that of the rut read ahead, as on the soil library.
            const FFarmSample F = Ctx.Farm->Sample(X, Y, &SoilClassFromTexture(ESoilTexture::Medium), 0.0,
                                                   Ctx.Farm->Ruts().CellAt(X, Y), S.RutDepthM, &Inputs.FarmCell);
            if (F.bOnFarm)
                S.Theta = F.Theta;
        }
        Inputs.Class = nullptr;
        return;
    }
    const FSoilClassAt C = SoilLibraryClassAt(Ctx.Soil, X, Y, &Inputs.UnitCell);
    G.Class = C.Class;
    G.Rule = C.Rule;
    // The farm's water needs the density, the density needs the tillage: read the cell once, the water after.
    const FRutMap::FCellView Cell =
        Ruts ? FRutMapFastAccess::CellAt(*Ruts, X, Y, Inputs.ContactRuts) : FRutMap::FCellView{};
    G.bTilled = Cell.bTilled;
    // Tilled ground: the loose density, no root cohesion, no traffic compaction.
    const double Compaction = G.bTilled ? 0.0 : T.TrafficCompaction;
    const double Root = G.bTilled ? 0.0 : T.RootCohesionPa;
    G.UndisturbedDensityKgM3 = UndisturbedDensityKgM3(*C.Class, G.bTilled, Compaction, Config.Soil.DensityKgM3);
    const double Rho = CompactedDensity(*C.Class, G.UndisturbedDensityKgM3, S.RutDepthM, Config.Soil.CompactionLayerM);
    if (bFarm)
    {
        // The sub-grid water of the tracks is that of the rut the wheel runs in (read at RutX, RutY, ahead of it).
        const FFarmSample F = Ctx.Farm->Sample(X, Y, C.Class, Rho, Cell, S.RutDepthM, &Inputs.FarmCell);
        if (F.bOnFarm)
        {
            S.Theta = F.Theta;
            Wetness = F.Wetness;
            S.WaterDepthM = F.WaterDepthM;
        }
    }
    S.Model = EGroundModel::SoilLibrary;
    if (Inputs.Class != C.Class || Inputs.Theta != S.Theta || Inputs.DensityKgM3 != Rho || Inputs.Wetness != Wetness ||
        Inputs.RootCohesionPa != Root)
    {
        S.Soil = SoilStateAt(*C.Class, S.Theta, Rho, Wetness, Root);
        Inputs.Class = C.Class, Inputs.Theta = S.Theta, Inputs.DensityKgM3 = Rho;
        Inputs.Wetness = Wetness, Inputs.RootCohesionPa = Root;
    }
}
} // namespace

void PrefetchGroundUnderWheel(const FGroundContext& Ctx, const FSoilInputs& Inputs)
{
    // The cells the look-ups handed back, not the point again: the same lines for a third of the work.
    if (Ctx.Source.Polygons)
        Ctx.Source.Polygons->PrefetchBucket(Inputs.SurfaceBucket);
    if (Ctx.Soil.Units)
        Ctx.Soil.Units->Grid.PrefetchCell(Inputs.UnitCell);
    if (Ctx.Farm)
        Ctx.Farm->PrefetchCell(Inputs.FarmCell);
    // The rut cell of the contact (the read point lies a few cells ahead, mostly in the same row of the same chunk).
    if (const FRutMap* Ruts = Ctx.Farm ? &Ctx.Farm->Ruts() : Ctx.VehicleRuts)
        FRutMapFastAccess::PrefetchRead(*Ruts, Inputs.ContactRuts);
}

FWheelGround GroundUnderWheel(const FGroundContext& Ctx, double X, double Y, double RutX, double RutY,
                              double MaxSinkageM)
{
    FWheelGround G;
    FSoilInputs Fresh; // no soil state held, no hint: every look-up from scratch
    FillGround(Ctx, X, Y, RutX, RutY, MaxSinkageM, Fresh, G);
    return G;
}

void UpdateGroundUnderWheel(const FGroundContext& Ctx, double X, double Y, double RutX, double RutY,
                            double MaxSinkageM, FSoilInputs& Inputs, FWheelGround& InOut)
{
    FillGround(Ctx, X, Y, RutX, RutY, MaxSinkageM, Inputs, InOut);
}
} // namespace Acres
