// AcresFarmRuntime.cpp: water, ruts, tillage and saves of the farm. The water model is this project's design
// (Docs/SoilWater.md).
#include "AcresFarmRuntime.h"

#include "AcresFileIO.h"
#include "AcresSimModel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace Acres
{
namespace
{
constexpr char SaveMagic[8] = {'A', 'C', 'R', 'E', 'S', 'F', 'R', 'M'};
constexpr uint32_t SaveVersion = 1;
constexpr double CellAreaM2 = WaterCellM * WaterCellM;
constexpr double HardRunoffMS = 20e-3 / 3600.0; // [m/s] ponded water leaves a hard surface at 20 mm/h
// [m^3] V_0 of the ruts' fill share: the water film of full wetness (2 mm) over a cell (Docs/SoilWater.md).
constexpr double MinRutFillVolumeM3 = FullWetnessWaterM * CellAreaM2;

template <typename T>
void Put(std::string& Out, const T& V)
{
    char B[sizeof(T)];
    std::memcpy(B, &V, sizeof(T));
    Out.append(B, sizeof(T));
}

struct FReader
{
    const std::string& In;
    size_t At = 0;
    bool bGood = true;
    template <typename T>
    T Get()
    {
        T V{};
        if (At + sizeof(T) > In.size())
        {
            bGood = false;
            return V;
        }
        std::memcpy(&V, In.data() + At, sizeof(T));
        At += sizeof(T);
        return V;
    }
    void Bytes(void* Out, size_t N)
    {
        if (At + N > In.size())
        {
            bGood = false;
            return;
        }
        std::memcpy(Out, In.data() + At, N);
        At += N;
    }
};
} // namespace

bool FAcresFarmRuntime::Init(const FFarmLayout& L, std::string& Error)
{
    if (L.Width == 0 || L.Height == 0 || static_cast<uint64_t>(L.Width) * L.Height > 50'000'000ull)
    {
        Error = "farm layout: the water grid needs 1 .. 50 million cells";
        return false;
    }
    if (std::fmod(L.OriginXM, WaterCellM) != 0.0 || std::fmod(L.OriginYM, WaterCellM) != 0.0)
    {
        Error = "farm layout: the origin must lie on multiples of 4 m (the rut chunks align with the water cells)";
        return false;
    }
    if (!(L.MaxRutDepthM > 0.0 && L.MaxRutDepthM <= MaxRutDepthM))
    {
        Error = "farm layout: the rut limit must be in 0 .. 0.35 m";
        return false;
    }
    OriginX = L.OriginXM, OriginY = L.OriginYM, GridWidth = L.Width, GridHeight = L.Height, Time = 0.0;
    RutLimitM = L.MaxRutDepthM;
    const size_t N = static_cast<size_t>(GridWidth) * GridHeight;
    Theta.assign(N, 0.2f);
    Pond.assign(N, 0.0f);
    Film.assign(N, 0.0f);
    Classes.assign(N, nullptr);
    Compaction.assign(N, 0.0f);
    RutMap.Clear();
    ClassWater.clear();
    for (const FSoilClass& Cls : SoilLibrary())
        ClassWater.push_back({SaturatedThetaAtDensity(Cls, Cls.FirmDensityKgM3), FieldCapacityTheta(Cls), WiltingTheta(Cls)});
    LayoutHash = FnvOffsetBasis;
    // The class's field capacity, theta_s and table index, computed once per run of cells of one class (pure
    // functions of the class: the same values as a call per cell).
    const FSoilClass* LastClass = nullptr;
    double LastFieldCapacity = 0.0, LastThetaS = 0.0;
    std::optional<size_t> LastIndex;
    const FSoilClass* const DefaultClass = L.ClassAt ? nullptr : FindSoilClass("silt_loam");
    for (uint32_t R = 0; R < GridHeight; ++R)
        for (uint32_t C = 0; C < GridWidth; ++C)
        {
            const double X = OriginX + (C + 0.5) * WaterCellM, Y = OriginY + (R + 0.5) * WaterCellM;
            const size_t I = Index(C, R);
            Classes[I] = L.ClassAt ? L.ClassAt(X, Y) : DefaultClass;
            Compaction[I] = static_cast<float>(L.TrafficCompactionAt ? std::clamp(L.TrafficCompactionAt(X, Y), 0.0, 1.0) : 0.0);
            if (Classes[I] && Classes[I] != LastClass)
            {
                LastClass = Classes[I];
                LastFieldCapacity = FieldCapacityTheta(*LastClass);
                LastThetaS = SaturatedThetaAtDensity(*LastClass, LastClass->FirmDensityKgM3);
                LastIndex = SoilLibraryIndexOf(*LastClass);
            }
            if (Classes[I])
            {
                const double T = L.InitialThetaAt ? L.InitialThetaAt(X, Y) : LastFieldCapacity;
                Theta[I] = static_cast<float>(std::clamp(T, Classes[I]->ThetaResidual, LastThetaS));
            }
            // The class's table index (-1 hard; -2 and its id for a class outside the table).
            const std::optional<size_t> ClassIndex = Classes[I] ? LastIndex : std::nullopt;
            const char Id = !Classes[I] ? char(-1) : ClassIndex ? static_cast<char>(*ClassIndex) : char(-2);
            LayoutHash = Fnv1a(&Id, 1, LayoutHash);
            if (Classes[I] && !ClassIndex)
                LayoutHash = Fnv1a(Classes[I]->Id, std::strlen(Classes[I]->Id), LayoutHash);
            LayoutHash = Fnv1a(&Compaction[I], sizeof(float), LayoutHash);
        }
    return true;
}

bool FAcresFarmRuntime::CellOf(double X, double Y, uint32_t& C, uint32_t& R) const
{
    const double U = (X - OriginX) * (1.0 / WaterCellM), V = (Y - OriginY) * (1.0 / WaterCellM); // exact: 1/4 m
    if (!(U >= 0 && V >= 0 && U < GridWidth && V < GridHeight))
        return false; // also NaN
    C = static_cast<uint32_t>(U), R = static_cast<uint32_t>(V); // non-negative: truncation is the floor
    return true;
}

void FAcresFarmRuntime::PrefetchCell(int64_t Cell) const
{
    if (Cell < 0 || static_cast<size_t>(Cell) >= Theta.size())
        return;
    // The cell's pond and film, and the rows above and below for the blend of BlendTheta.
    const size_t I = static_cast<size_t>(Cell), Row = GridWidth;
    const size_t Below = I >= Row ? I - Row : I, Above = I + Row < Theta.size() ? I + Row : I;
    PrefetchBytes(&Pond[I], sizeof(float));
    PrefetchBytes(&Film[I], sizeof(float));
    PrefetchBytes(&Theta[Below], sizeof(float));
    PrefetchBytes(&Theta[I], sizeof(float));
    PrefetchBytes(&Theta[Above], sizeof(float));
    PrefetchBytes(&Classes[Below], sizeof(const FSoilClass*));
    PrefetchBytes(&Classes[I], sizeof(const FSoilClass*));
    PrefetchBytes(&Classes[Above], sizeof(const FSoilClass*));
}

FAcresFarmRuntime::FBlendCells FAcresFarmRuntime::BlendCellsAt(double X, double Y) const
{
    // Bilinear between the centres of the four nearest cells, clamped at the grid's edges, in the order of the sums:
    // (0, 0), (1, 0), (0, 1), (1, 1).
    FBlendCells B;
    const double U = (X - OriginX) * (1.0 / WaterCellM) - 0.5, V = (Y - OriginY) * (1.0 / WaterCellM) - 0.5;
    if (!(std::abs(U) < 1e12 && std::abs(V) < 1e12))
        return B;
    B.bInside = true;
    const double U0 = static_cast<double>(FloorToInt(U)), V0 = static_cast<double>(FloorToInt(V));
    const double Fu = U - U0, Fv = V - V0;
    for (int Dv = 0; Dv <= 1; ++Dv)
        for (int Du = 0; Du <= 1; ++Du)
        {
            const int64_t C = std::clamp<int64_t>(static_cast<int64_t>(U0) + Du, 0, GridWidth - 1);
            const int64_t R = std::clamp<int64_t>(static_cast<int64_t>(V0) + Dv, 0, GridHeight - 1);
            B.Cells[2 * Dv + Du] = Index(static_cast<uint32_t>(C), static_cast<uint32_t>(R));
            B.Weights[2 * Dv + Du] = (Du ? Fu : 1.0 - Fu) * (Dv ? Fv : 1.0 - Fv);
        }
    return B;
}

double FAcresFarmRuntime::BlendTheta(const FBlendCells& B) const
{
    // Hard cells take their soil neighbours' value.
    if (!B.bInside)
        return 0.2;
    const size_t* Cells = B.Cells;
    // Four soil cells of one water content (a field between rains): the value the sum below returns for them.
    const float T0 = Theta[Cells[0]];
    if (Classes[Cells[0]] && Classes[Cells[1]] && Classes[Cells[2]] && Classes[Cells[3]] && T0 == Theta[Cells[1]] &&
        T0 == Theta[Cells[2]] && T0 == Theta[Cells[3]])
        return T0;
    double Sum = 0.0, Weight = 0.0;
    float First = NAN;
    bool bAllEqual = true;
    for (int K = 0; K < 4; ++K)
    {
        const size_t I = Cells[K];
        if (!Classes[I])
            continue;
        Sum += B.Weights[K] * Theta[I];
        Weight += B.Weights[K];
        if (std::isnan(First))
            First = Theta[I];
        bAllEqual = bAllEqual && Theta[I] == First;
    }
    if (bAllEqual && !std::isnan(First))
        return First; // equal neighbours: the blend is their value, exactly
    return Weight > 0.0 ? Sum / Weight : 0.2;
}

FAcresFarmRuntime::FBlendWater FAcresFarmRuntime::BlendWater(const FBlendCells& B) const
{
    // Blended over the cells of the water content (hard cells left out, as in BlendTheta), so that none of them has a
    // jump where a wheel goes from one 4 m cell to the next:
    //  - the share of their depth to which standing water fills the ruts, min(1, pond / max(rut volume, V_0)) per
    //    cell, V_0 = 2 mm over the cell: ruts that hold less than that fill in proportion to the pond, so the share
    //    does not jump from 0 to 1 where the first water or the first rut of a cell appears;
    //  - the open water over the ruts, max(0, pond - rut volume) / cell area [m];
    //  - the rain film [m].
    FBlendWater W;
    if (!B.bInside)
        return W;
    double Weight = 0.0;
    for (int K = 0; K < 4; ++K)
    {
        const size_t I = B.Cells[K];
        if (!Classes[I])
            continue;
        if (Pond[I] > 0.0f)
        {
            const double RutVolume = RutVolumeM3(static_cast<uint32_t>(I % GridWidth), static_cast<uint32_t>(I / GridWidth));
            const double Holds = std::max(RutVolume, MinRutFillVolumeM3);
            W.RutFill += B.Weights[K] * (Holds > Pond[I] ? Pond[I] / Holds : 1.0);
            W.OpenM += B.Weights[K] * (std::max(0.0, Pond[I] - RutVolume) / CellAreaM2);
        }
        W.FilmM += B.Weights[K] * Film[I];
        Weight += B.Weights[K];
    }
    if (Weight > 0.0)
        W.RutFill /= Weight, W.OpenM /= Weight, W.FilmM /= Weight;
    return W;
}

double FAcresFarmRuntime::RutVolumeM3(uint32_t C, uint32_t R) const
{
    return RutMap.ChunkVolumeM3(OriginX + (C + 0.5) * WaterCellM, OriginY + (R + 0.5) * WaterCellM);
}

FFarmSample FAcresFarmRuntime::Sample(double X, double Y, const FSoilClass* Class, double DensityKgM3,
                                      int64_t* WaterCell) const
{
    return Sample(X, Y, Class, DensityKgM3, RutMap.CellAt(X, Y), -1.0, WaterCell);
}

FFarmSample FAcresFarmRuntime::Sample(double X, double Y, const FSoilClass* Class, double DensityKgM3,
                                      const FRutMap::FCellView& Cell, double TrackRutDepthM, int64_t* WaterCell) const
{
    if (WaterCell)
        *WaterCell = -1;
    // The chunk of the point is its water cell's chunk: Cell carries the cell's rut and the cell's rut volume.
    FFarmSample S;
    S.RutDepthM = Cell.DepthM;
    S.bTilled = Cell.bTilled;
    uint32_t C = 0, R = 0;
    if (!CellOf(X, Y, C, R))
        return S; // outside the farm: the template's values stay with the caller
    S.bOnFarm = true;
    const size_t I = Index(C, R);
    if (WaterCell)
        *WaterCell = static_cast<int64_t>(I);
    if (!Class || !Classes[I])
    {
        // A hard surface: the cell's open water (no ruts), the water depth over 2 mm, at most 1.
        const double RutVolume = Cell.ChunkVolumeM3;
        const double Fill = RutVolume > 0.0 ? std::min(1.0, Pond[I] / RutVolume) : 0.0;
        S.WaterDepthM = std::max(0.0, Pond[I] - RutVolume) / CellAreaM2 + Fill * S.RutDepthM;
        S.Wetness = std::min(1.0, S.WaterDepthM / FullWetnessWaterM);
        return S;
    }
    const FBlendCells Blend = BlendCellsAt(X, Y); // once, for the water content and the standing water
    const FBlendWater Water = BlendWater(Blend);
    // Standing water fills the ruts first, then covers the cells: the blended open water plus the blended fill share
    // of the rut at the point (continuous across the 4 m cells, as the water content).
    S.WaterDepthM = Water.OpenM + Water.RutFill * S.RutDepthM;
    S.Theta = BlendTheta(Blend);
    const double ThetaS = SaturatedThetaAtDensity(*Class, std::clamp(DensityKgM3, 0.7 * Class->LooseDensityKgM3,
                                                                      Class->MaxDensityKgM3));
    // Sub-grid value of the wheel tracks (Docs/SoilWater.md): the water standing in the rut the wheel runs in, taken
    // into the 0.3 m layer below it, at most to theta_s: theta += min(theta_s - theta, f z_rut / 0.3 m), with f the
    // blended fill share of the ruts. It vanishes with the rut and with the water, so the water content under a moving
    // wheel has no jump where a rut or a 4 m cell begins; and it is the rut of earlier passes (read ahead of the
    // contact), not the wheel's own rut of the last step.
    const double TrackRut = TrackRutDepthM >= 0.0 ? TrackRutDepthM : S.RutDepthM;
    if (TrackRut > 0.0)
    {
        const double TrackWaterM = Water.RutFill * TrackRut;
        S.Theta += std::min(std::max(0.0, ThetaS - S.Theta), TrackWaterM / SoilLayerM);
    }
    const double ThetaFc = FieldCapacityThetaAt(*Class, DensityKgM3);
    S.LayerWetting = ThetaS > ThetaFc ? std::clamp((S.Theta - ThetaFc) / (ThetaS - ThetaFc), 0.0, 1.0) : 0.0;
    S.RainFilm = std::min(1.0, Water.FilmM / FullWetnessFilmM);
    S.Wetness = std::min(1.0, std::max({S.LayerWetting, S.RainFilm, S.WaterDepthM / FullWetnessWaterM}));
    return S;
}

void FAcresFarmRuntime::Wheel(double X, double Y, double HeadingRad, double BackM, double AheadM, double WidthM,
                              double WheelDepthM)
{
    RutMap.PressFootprint(X, Y, HeadingRad, BackM, AheadM, WidthM, WheelDepthM);
}

void FAcresFarmRuntime::Wheel(double X, double Y, const FSinCos& Heading, double BackM, double AheadM, double WidthM,
                              double WheelDepthM)
{
    RutMap.PressFootprint(X, Y, Heading, BackM, AheadM, WidthM, WheelDepthM);
}

void FAcresFarmRuntime::Till(double X, double Y, double HeadingRad, double WidthM, double LengthM)
{
    const double Cx = std::cos(HeadingRad), Cy = std::sin(HeadingRad);
    const int Along = static_cast<int>(std::ceil(LengthM / FootprintStepM));
    const int Across = static_cast<int>(std::ceil(WidthM / FootprintStepM));
    for (int I = 0; I <= Along; ++I)
        for (int K = 0; K <= Across; ++K)
        {
            const double S = -0.5 * LengthM + std::min(LengthM, I * FootprintStepM);
            const double T = -0.5 * WidthM + std::min(WidthM, K * FootprintStepM);
            RutMap.Till(X + S * Cx - T * Cy, Y + S * Cy + T * Cx);
        }
}

void FAcresFarmRuntime::SetTheta(double Value)
{
    SetTheta(-INFINITY, -INFINITY, INFINITY, INFINITY, Value);
}

void FAcresFarmRuntime::SetTheta(double MinX, double MinY, double MaxX, double MaxY, double Value)
{
    for (uint32_t R = 0; R < GridHeight; ++R)
        for (uint32_t C = 0; C < GridWidth; ++C)
        {
            const double X = OriginX + (C + 0.5) * WaterCellM, Y = OriginY + (R + 0.5) * WaterCellM;
            if (X >= MinX && X <= MaxX && Y >= MinY && Y <= MaxY && Classes[Index(C, R)])
                Theta[Index(C, R)] = static_cast<float>(Value);
        }
}

void FAcresFarmRuntime::AddPondM(double X, double Y, double DepthM)
{
    uint32_t C = 0, R = 0;
    if (CellOf(X, Y, C, R))
        Pond[Index(C, R)] += static_cast<float>(std::max(0.0, DepthM) * CellAreaM2);
}

void FAcresFarmRuntime::Advance(double Dt, const FFarmWeather& W)
{
    if (!(Dt > 0.0))
        return;
    const double Rain = std::max(0.0, W.RainMmH) * 1e-3 / 3600.0;             // [m/s]
    const double Evap = std::max(0.0, W.EvaporationMmDay) * 1e-3 / 86400.0;   // [m/s]
    const double FilmDecay = std::exp(-Dt / RainFilmTimeS);
    // The class's table row, looked up once per run of cells of the same class (neighbours share it).
    const FSoilClass* RowOf = nullptr;
    std::optional<size_t> RowIndex;
    // The rut volumes of the cells that have a chunk, in cell order: one pass over the (sparse) chunks instead of a
    // hash look-up per cell. The origin is on 4 m (Init) and a chunk is 4 m, so the chunk (Cx, Cy) is the cell
    // (Cx - origin / 4 m, Cy - origin / 4 m), the chunk that RutVolumeM3 finds at the cell's centre; a cell without
    // a chunk has the volume 0, as there.
    std::vector<std::pair<size_t, float>> ChunkVolumes;
    ChunkVolumes.reserve(RutMap.AllChunks().size());
    {
        const int64_t Cx0 = static_cast<int64_t>(std::floor(OriginX / WaterCellM)),
                      Cy0 = static_cast<int64_t>(std::floor(OriginY / WaterCellM));
        for (const auto& [Key, Chunk] : RutMap.AllChunks())
        {
            int64_t Cx = 0, Cy = 0;
            FRutMap::ChunkCoords(Key, Cx, Cy);
            if (Cx >= Cx0 && Cy >= Cy0 && Cx - Cx0 < GridWidth && Cy - Cy0 < GridHeight)
                ChunkVolumes.emplace_back(Index(static_cast<uint32_t>(Cx - Cx0), static_cast<uint32_t>(Cy - Cy0)),
                                          Chunk.VolumeM3);
        }
        std::sort(ChunkVolumes.begin(), ChunkVolumes.end());
    }
    size_t NextChunk = 0;
    // Mualem's K(S_e) of the last cell that drained: neighbours of one class and one water content have the same
    // S_e, and the law is a function of (S_e, class) alone, so the memo gives the same bits as the call.
    const FSoilClass* MualemClass = nullptr;
    double MualemSe = -1.0, MualemK = 0.0;
    for (uint32_t R = 0; R < GridHeight; ++R)
        for (uint32_t C = 0; C < GridWidth; ++C)
        {
            const size_t I = Index(C, R);
            double CellRutVolumeM3 = 0.0;
            if (NextChunk < ChunkVolumes.size() && ChunkVolumes[NextChunk].first == I)
                CellRutVolumeM3 = ChunkVolumes[NextChunk++].second;
            // Rain film: d(film)/dt = rain - film / tau, exactly integrated over the step.
            Film[I] = static_cast<float>(Rain * RainFilmTimeS + (Film[I] - Rain * RainFilmTimeS) * FilmDecay);
            double PondM = Pond[I] / CellAreaM2 + Rain * Dt;                  // [m] water on the surface
            double EvapLeft = Evap * Dt;
            const double FromPond = std::min(PondM, EvapLeft);
            PondM -= FromPond;
            EvapLeft -= FromPond;
            const FSoilClass* Cls = Classes[I];
            if (!Cls)
            {
                PondM = std::max(0.0, PondM - HardRunoffMS * Dt);             // hard: runoff to the verges
                Pond[I] = static_cast<float>(PondM * CellAreaM2);
                continue;
            }
            if (Cls != RowOf)
                RowOf = Cls, RowIndex = SoilLibraryIndexOf(*Cls);
            const std::optional<size_t> ClassIndex = RowIndex;
            const FClassWater Water = ClassIndex && *ClassIndex < ClassWater.size()
                                          ? ClassWater[*ClassIndex]
                                          : FClassWater{SaturatedThetaAtDensity(*Cls, Cls->FirmDensityKgM3),
                                                        FieldCapacityTheta(*Cls), WiltingTheta(*Cls)};
            const double ThetaS = Water.ThetaS;
            double Th = Theta[I];
            const double Se = EffectiveSaturation(Th, Cls->ThetaResidual, ThetaS);
            // Infiltration: K_s with a suction boost when dry (Green-Ampt in spirit), less on compacted cells.
            const double RuttedShare = std::min(1.0, CellRutVolumeM3 / (CellAreaM2 * 0.02));
            const double Compacted = std::max<double>(Compaction[I], RuttedShare);
            const double Capacity = Cls->ConductivityMS * (1.0 + 2.0 * (1.0 - Se)) * (1.0 - 0.8 * Compacted);
            const double Infiltration = std::min({PondM, Capacity * Dt, std::max(0.0, ThetaS - Th) * SoilLayerM});
            Th += Infiltration / SoilLayerM;
            PondM -= Infiltration;
            // Drainage below the layer above field capacity, at the unsaturated conductivity (unit gradient).
            const double ThetaFc = Water.ThetaFc;
            if (Th > ThetaFc)
            {
                const double SeNow = EffectiveSaturation(Th, Cls->ThetaResidual, ThetaS);
                if (Cls != MualemClass || !(SeNow == MualemSe))
                    MualemClass = Cls, MualemSe = SeNow, MualemK = MualemConductivityMS(SeNow, Cls->ConductivityMS, Cls->VgN);
                const double Drain = std::min(MualemK * Dt,
                                              (Th - ThetaFc) * SoilLayerM);
                Th -= Drain / SoilLayerM;
            }
            // Evaporation from the soil, scaled from field capacity (full) to the wilting point (none).
            const double ThetaWp = Water.ThetaWp;
            const double Beta = std::clamp((Th - ThetaWp) / std::max(1e-6, ThetaFc - ThetaWp), 0.0, 1.0);
            Th -= std::min(EvapLeft * Beta, std::max(0.0, Th - Cls->ThetaResidual) * SoilLayerM) / SoilLayerM;
            Theta[I] = static_cast<float>(Th);
            Pond[I] = static_cast<float>(PondM * CellAreaM2);
        }
    Time += Dt;
}

// ---- Saves ---------------------------------------------------------------------------------------------------------
// Layout: "ACRESFRM", u32 version, u32 reserved, u64 payload bytes, u64 FNV-1a of the payload, payload:
//   f64 origin x, origin y, time; u32 width, height; u64 layout hash; f32 theta[], pond[], film[];
//   u64 chunk count; per chunk: u64 key, u16 depth[256], u8 tilled[32]; u64 end marker.

std::string FAcresFarmRuntime::SerializedPayload() const
{
    // Chunks in key order, so the same state gives the same bytes.
    std::vector<uint64_t> Keys;
    Keys.reserve(RutMap.AllChunks().size());
    for (const auto& [Key, Chunk] : RutMap.AllChunks())
        Keys.push_back(Key);
    std::sort(Keys.begin(), Keys.end());
    std::string P;
    P.reserve(3 * sizeof(double) + 2 * sizeof(uint32_t) + 3 * sizeof(uint64_t) +
              (Theta.size() + Pond.size() + Film.size()) * sizeof(float) +
              Keys.size() * (sizeof(uint64_t) + sizeof(FRutMap::FChunk::Depth) + sizeof(FRutMap::FChunk::Tilled)));
    Put(P, OriginX);
    Put(P, OriginY);
    Put(P, Time);
    Put(P, GridWidth);
    Put(P, GridHeight);
    Put(P, LayoutHash);
    for (const std::vector<float>* V : {&Theta, &Pond, &Film})
        P.append(reinterpret_cast<const char*>(V->data()), V->size() * sizeof(float));
    Put<uint64_t>(P, Keys.size());
    for (uint64_t Key : Keys)
    {
        const FRutMap::FChunk& C = RutMap.AllChunks().at(Key);
        Put(P, Key);
        P.append(reinterpret_cast<const char*>(C.Depth), sizeof C.Depth);
        P.append(reinterpret_cast<const char*>(C.Tilled), sizeof C.Tilled);
    }
    Put<uint64_t>(P, 0x454e44534156454eull); // "NEVASDNE": the end marker
    return P;
}

std::string FAcresFarmRuntime::SerializedHeader(const std::string& Payload)
{
    std::string Out(SaveMagic, 8);
    Put(Out, SaveVersion);
    Put<uint32_t>(Out, 0);
    Put<uint64_t>(Out, Payload.size());
    Put<uint64_t>(Out, Fnv1a(Payload.data(), Payload.size()));
    return Out;
}

std::string FAcresFarmRuntime::Serialize() const
{
    const std::string P = SerializedPayload();
    std::string Out = SerializedHeader(P);
    Out.reserve(Out.size() + P.size());
    return Out.append(P);
}

bool FAcresFarmRuntime::Deserialize(const std::string& Bytes, const std::string& FileName, std::string& Error)
{
    FAcresFarmRuntime Next = *this; // parse into a copy; the live state changes only on success
    if (!ParseSaved(Bytes, FileName, Next, Error))
        return false;
    *this = std::move(Next);
    return true;
}

bool FAcresFarmRuntime::ParseSaved(const std::string& Bytes, const std::string& FileName, FAcresFarmRuntime& Next,
                                   std::string& Error) const
{
    FReader H{Bytes};
    char Magic[8] = {};
    H.Bytes(Magic, 8);
    if (!H.bGood || std::memcmp(Magic, SaveMagic, 8) != 0)
    {
        Error = FileName + ": not an Acres farm state (no ACRESFRM header)";
        return false;
    }
    const uint32_t Version = H.Get<uint32_t>();
    const uint32_t Reserved = H.Get<uint32_t>();
    const uint64_t Size = H.Get<uint64_t>(), Sum = H.Get<uint64_t>();
    if (!H.bGood || Version != SaveVersion)
    {
        Error = !H.bGood ? FileName + ": the header is cut short (" + std::to_string(Bytes.size()) + " bytes)"
                         : FileName + ": farm state version " + std::to_string(Version) +
                               ": not readable by this build, which reads only version " + std::to_string(SaveVersion);
        return false;
    }
    if (Reserved != 0)
    {
        Error = FileName + ": the reserved header field is not 0: corrupt";
        return false;
    }
    if (Bytes.size() - H.At != Size)
    {
        Error = FileName + ": " + std::to_string(Bytes.size()) + " bytes, where the header promises " +
                (Size > Bytes.size() * 2 + (1ull << 40) ? std::string("an absurd size")
                                                        : std::to_string(Size + H.At) + " bytes") +
                " (" + std::to_string(H.At) + " of header and " + std::to_string(Size) +
                " of payload): truncated or padded";
        return false;
    }
    if (Fnv1a(Bytes.data() + H.At, Size) != Sum)
    {
        Error = FileName + ": checksum mismatch: the file is corrupt";
        return false;
    }
    FReader R{Bytes, H.At};
    Next.OriginX = R.Get<double>();
    Next.OriginY = R.Get<double>();
    Next.Time = R.Get<double>();
    const uint32_t W = R.Get<uint32_t>(), Ht = R.Get<uint32_t>();
    const uint64_t Layout = R.Get<uint64_t>();
    if (!R.bGood || W != GridWidth || Ht != GridHeight || Layout != LayoutHash || Next.OriginX != OriginX ||
        Next.OriginY != OriginY)
    {
        if (W != GridWidth || Ht != GridHeight)
            Error = FileName + ": the farm state is for another map (its water grid is " + std::to_string(W) + " x " +
                    std::to_string(Ht) + " cells, this map's " + std::to_string(GridWidth) + " x " +
                    std::to_string(GridHeight) + ")";
        else if (Layout != LayoutHash)
            Error = FileName + ": the farm state is for another map (a grid of the same size, " + std::to_string(W) +
                    " x " + std::to_string(Ht) + " cells, with other soil classes or traffic compaction)";
        else
            Error = FileName + ": the farm state is for another map (another origin)";
        return false;
    }
    for (std::vector<float>* V : {&Next.Theta, &Next.Pond, &Next.Film})
        R.Bytes(V->data(), V->size() * sizeof(float));
    const uint64_t Chunks = R.Get<uint64_t>();
    if (!R.bGood || Chunks > (Bytes.size() - R.At) / (sizeof(uint64_t) + sizeof(FRutMap::FChunk::Depth)))
    {
        Error = FileName + ": the rut section is corrupt";
        return false;
    }
    Next.RutMap.Clear();
    uint64_t LastKey = 0;
    for (uint64_t K = 0; K < Chunks && R.bGood; ++K)
    {
        const uint64_t Key = R.Get<uint64_t>();
        if (K > 0 && Key <= LastKey)
        {
            Error = FileName + ": the rut chunks are not in key order (a save is canonical): corrupt";
            return false;
        }
        LastKey = Key;
        int64_t Cx = 0, Cy = 0;
        FRutMap::ChunkCoords(Key, Cx, Cy);
        // The origin is on 4 m (Init), a chunk is 4 m: chunk coordinates of the grid start at origin / 4 m.
        const int64_t Cx0 = static_cast<int64_t>(std::floor(OriginX / WaterCellM)) - RutChunkMarginChunks,
                      Cy0 = static_cast<int64_t>(std::floor(OriginY / WaterCellM)) - RutChunkMarginChunks;
        if (!(Cx >= Cx0 && Cy >= Cy0 && Cx < Cx0 + GridWidth + 2 * RutChunkMarginChunks &&
              Cy < Cy0 + GridHeight + 2 * RutChunkMarginChunks))
        {
            Error = FileName + ": a rut chunk at (" + std::to_string(Cx * 4) + ", " + std::to_string(Cy * 4) +
                    ") m lies outside the map and its margin of " + std::to_string(RutChunkMarginChunks * 4) +
                    " m: the save is sound (its checksum holds) but was made for another map or configuration";
            return false;
        }
        FRutMap::FChunk C;
        R.Bytes(C.Depth, sizeof C.Depth);
        R.Bytes(C.Tilled, sizeof C.Tilled);
        double Volume = 0.0;
        for (uint16_t D : C.Depth)
        {
            // RutLimitM is DeepestRutM of the layout (RutAfterPass's invariant): no number of passes goes deeper.
            if (D * FRutMap::DepthUnitM > RutLimitM + FRutMap::DepthUnitM)
            {
                Error = FileName + ": a rut of " + std::to_string(D * FRutMap::DepthUnitM) +
                        " m, deeper than the ruts of this farm's sinkage limit can be (" + std::to_string(RutLimitM) +
                        " m = min(0.35, 0.65 z_max)): the save is sound (its checksum holds) but was made under "
                        "another configuration, with a deeper sinkage limit: load it with that configuration";
                return false;
            }
            Volume += D * FRutMap::DepthUnitM * RutCellM * RutCellM;
        }
        C.VolumeM3 = static_cast<float>(Volume);
        Next.RutMap.RestoreChunk(Key, C);
    }
    const uint64_t End = R.Get<uint64_t>();
    if (!R.bGood || End != 0x454e44534156454eull || R.At != Bytes.size())
    {
        Error = FileName + ": the farm state ends early or has extra bytes";
        return false;
    }
    for (size_t I = 0; I < Next.Theta.size(); ++I)
    {
        // A soil cell between its class's residual and saturated water content (the water model never leaves that
        // range; 1e-4 for the float rounding); a hard cell in 0 .. 1.
        const float V = Next.Theta[I];
        const FSoilClass* Cls = Classes[I];
        double Lo = 0.0, Hi = 1.0;
        if (Cls)
        {
            const std::optional<size_t> ClassIndex = SoilLibraryIndexOf(*Cls);
            Lo = Cls->ThetaResidual - 1e-4;
            Hi = (ClassIndex && *ClassIndex < ClassWater.size() ? ClassWater[*ClassIndex].ThetaS
                                                 : SaturatedThetaAtDensity(*Cls, Cls->FirmDensityKgM3)) + 1e-4;
        }
        if (!std::isfinite(V) || V < Lo || V > Hi)
        {
            Error = FileName + ": the water content of cell (" + std::to_string(I % GridWidth) + ", " +
                    std::to_string(I / GridWidth) + ") is " + std::to_string(V) + ": outside " +
                    std::to_string(std::max(0.0, Lo)) + " .. " + std::to_string(std::min(1.0, Hi)) +
                    (Cls ? std::string(" (") + Cls->Id + ": residual .. saturated)" : std::string(" (a hard cell)"));
            return false;
        }
    }
    for (const std::vector<float>* V : {&Next.Pond, &Next.Film})
        for (float X : *V)
            if (!std::isfinite(X) || X < 0.0f || X > 1e6f)
            {
                Error = FileName + ": standing water or a rain film that is negative or not finite";
                return false;
            }
    if (!std::isfinite(Next.Time) || Next.Time < 0.0)
    {
        Error = FileName + ": the farm time is negative or not finite";
        return false;
    }
    return true;
}

bool FAcresFarmRuntime::Save(const std::string& Path, std::string& Error) const
{
    // Never replace a save by one that cannot be loaded: the bytes pass the loader's own checks first.
    const std::string Bytes = Serialize();
    FAcresFarmRuntime Check = *this;
    std::string Why;
    if (!ParseSaved(Bytes, Path, Check, Why))
    {
        Error = Path + ": not saved, the state fails the loader's checks (" + Why + "); the old file is kept";
        return false;
    }
    return WriteFileAtomic(Path, Bytes, Error);
}

bool FAcresFarmRuntime::Load(const std::string& Path, std::string& Error)
{
    const auto Bytes = ReadWholeFile(Path, Error);
    return Bytes && Deserialize(*Bytes, Path, Error);
}

uint64_t FAcresFarmRuntime::Hash() const
{
    // FNV-1a of Serialize()'s bytes, the header and then the payload, without joining them.
    const std::string P = SerializedPayload();
    const std::string H = SerializedHeader(P);
    return Fnv1a(P.data(), P.size(), Fnv1a(H.data(), H.size()));
}

size_t FAcresFarmRuntime::MemoryBytes() const
{
    return sizeof(*this) + (Theta.capacity() + Pond.capacity() + Film.capacity() + Compaction.capacity()) * sizeof(float) +
           Classes.capacity() * sizeof(void*) + RutMap.MemoryBytes();
}
} // namespace Acres
