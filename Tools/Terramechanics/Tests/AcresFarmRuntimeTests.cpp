// Tests of AcresFarmRuntime: the blend, the wetness rules, tillage, the water model and the saves (round trip,
// truncated, corrupt, a crash in the middle of a save). The rut map itself: AcresRutMapTests.cpp.
#include "AcresFarmRuntime.h"
#include "AcresFileIO.h"
#include "AcresRutMap.h"
#include "AcresSimModel.h"
#include "TestSupport.h"

#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace Acres;

namespace
{
const FSoilClass& Silt() { return *FindSoilClass("silt_loam"); }

// A 10 x 10 cell farm (40 m x 40 m) of silt loam; the cells with C >= 8 are a hard surface.
FAcresFarmRuntime SmallFarm(double Theta = 0.25)
{
    FAcresFarmRuntime F;
    FFarmLayout L;
    L.Width = L.Height = 10;
    L.ClassAt = [](double X, double) -> const FSoilClass* { return X >= 32.0 ? nullptr : &Silt(); };
    L.InitialThetaAt = [Theta](double, double) { return Theta; };
    std::string Error;
    EXPECT_TRUE(F.Init(L, Error)) << Error;
    return F;
}

std::string TempPath(const std::string& Name)
{
    return (std::filesystem::temp_directory_path() / ("acres-" + Name + "-" + std::to_string(::getpid()))).string();
}
} // namespace

TEST(FarmSample, BilinearBlendOfTheFourNearestCells)
{
    FAcresFarmRuntime F = SmallFarm(0.20);
    F.SetTheta(8.0, 0.0, 12.0, 40.0, 0.30); // column 2 (centre x = 10) wetter
    const double Rho = Silt().FirmDensityKgM3;
    EXPECT_NEAR(F.Sample(10.0, 10.0, &Silt(), Rho).Theta, 0.30, 1e-6);   // a cell centre
    EXPECT_NEAR(F.Sample(6.0, 10.0, &Silt(), Rho).Theta, 0.20, 1e-6);    // the next centre
    EXPECT_NEAR(F.Sample(8.0, 10.0, &Silt(), Rho).Theta, 0.25, 1e-6);    // half way: the blend
    EXPECT_NEAR(F.Sample(9.0, 13.0, &Silt(), Rho).Theta, 0.275, 1e-6);   // three quarters
    EXPECT_TRUE(F.Sample(9.0, 13.0, &Silt(), Rho).bOnFarm);
    EXPECT_FALSE(F.Sample(-1.0, 13.0, &Silt(), Rho).bOnFarm);
}

TEST(FarmSample, WetnessOnSoilAndOnHardSurfaces)
{
    FAcresFarmRuntime F = SmallFarm(0.20);
    const double Rho = Silt().FirmDensityKgM3;
    // Soil below field capacity, dry surface: no wetness.
    EXPECT_DOUBLE_EQ(F.Sample(10, 10, &Silt(), Rho).Wetness, 0.0);
    // Standing water of 1 mm: wetness 0.5 (water depth / 2 mm).
    F.AddPondM(10, 10, 0.001);
    EXPECT_NEAR(F.Sample(10, 10, &Silt(), Rho).Wetness, 0.5, 1e-6);
    // The layer wetting dominates on a saturated layer.
    F.SetTheta(0.43);
    const FFarmSample Wet = F.Sample(22, 22, &Silt(), Rho);
    EXPECT_NEAR(Wet.Wetness, std::max({Wet.LayerWetting, Wet.RainFilm, Wet.WaterDepthM / 0.002}), 1e-12);
    EXPECT_NEAR(Wet.LayerWetting, 1.0, 1e-3);
    // Rain film: after 20 min of 2 mm/h rain the film is 2 mm/h x tau (1 - 1/e).
    FAcresFarmRuntime R = SmallFarm(0.20);
    R.Advance(1200.0, {2.0, 0.0});
    const double Film = 2e-3 / 3600.0 * 1200.0 * (1.0 - std::exp(-1.0));
    EXPECT_NEAR(R.Sample(10, 10, &Silt(), Rho).RainFilm, Film / 0.5e-3, 1e-3);
    // A hard surface: water depth / 2 mm, at most 1.
    F.AddPondM(36, 10, 0.001);
    EXPECT_NEAR(F.Sample(36, 10, nullptr, 0.0).Wetness, 0.5, 1e-6);
    F.AddPondM(36, 10, 0.010);
    EXPECT_DOUBLE_EQ(F.Sample(36, 10, nullptr, 0.0).Wetness, 1.0);
}

TEST(Tillage, RemovesRutsAndMarksCells)
{
    FAcresFarmRuntime F = SmallFarm();
    F.Wheel(10.0, 10.0, 0.0, 0.3, 0.3, 0.6, 0.05);
    EXPECT_NEAR(F.Sample(10.0, 10.0, &Silt(), 1450).RutDepthM, 0.0325, 1e-5);
    F.Till(10.0, 10.0, 0.0, 3.0, 2.0);
    const FFarmSample S = F.Sample(10.0, 10.0, &Silt(), 1450);
    EXPECT_DOUBLE_EQ(S.RutDepthM, 0.0);
    EXPECT_TRUE(S.bTilled);
    EXPECT_FALSE(F.Sample(20.0, 20.0, &Silt(), 1450).bTilled);
}

TEST(SoilWater, RainInfiltrationPondingDrainageEvaporation)
{
    const double Rho = Silt().FirmDensityKgM3;
    // Mass balance without drainage and evaporation: theta well below field capacity, 10 mm of rain in an hour.
    FAcresFarmRuntime F = SmallFarm(0.15);
    F.Advance(3600.0, {10.0, 0.0});
    const double Stored = (F.CellTheta(2, 2) - 0.15) * 0.3 + F.CellPondM3(2, 2) / 16.0;
    EXPECT_NEAR(Stored, 0.010, 1e-6);
    // Silt loam (K_s 6.5 mm/h, times 1 + 2 (1 - S_e) when dry) takes 10 mm/h; heavy rain ponds.
    EXPECT_LT(F.CellPondM3(2, 2), 1e-9);
    FAcresFarmRuntime Heavy = SmallFarm(0.15);
    Heavy.Advance(600.0, {100.0, 0.0});
    EXPECT_GT(Heavy.CellPondM3(2, 2), 0.0);
    // A rutted (compacted) cell infiltrates less: its pond is larger.
    FAcresFarmRuntime Rutted = SmallFarm(0.15);
    for (double Y = 0.1; Y < 4.0; Y += 0.6)
        Rutted.Wheel(2.0, Y, 0.0, 2.0, 2.0, 0.6, 0.10);
    Rutted.Advance(600.0, {100.0, 0.0});
    EXPECT_GT(Rutted.CellPondM3(0, 0), Heavy.CellPondM3(0, 0));
    // Standing water fills the ruts first: a little water stays in the rut, none on the open cell.
    FAcresFarmRuntime Ponds = SmallFarm(0.15);
    Ponds.Wheel(2.0, 2.0, 0.0, 1.0, 1.0, 0.6, 0.10);
    Ponds.AddPondM(2.0, 2.0, 0.0002);
    const FFarmSample InRut = Ponds.Sample(2.0, 2.0, &Silt(), Rho);
    const FFarmSample Beside = Ponds.Sample(3.5, 3.5, &Silt(), Rho);
    EXPECT_GT(InRut.WaterDepthM, 0.0);
    EXPECT_DOUBLE_EQ(Beside.WaterDepthM, 0.0);
    EXPECT_GT(InRut.Theta, Beside.Theta); // the sub-grid value of the wheel track
    // Drainage: a saturated layer drains towards field capacity over days, not below it.
    FAcresFarmRuntime D = SmallFarm(0.43);
    for (int I = 0; I < 24 * 10; ++I)
        D.Advance(3600.0, {0.0, 0.0});
    const double Fc = FieldCapacityTheta(Silt());
    EXPECT_LT(D.CellTheta(2, 2), 0.43);
    EXPECT_GE(D.CellTheta(2, 2), Fc - 1e-6);
    // Evaporation dries the layer; at the wilting point it stops.
    FAcresFarmRuntime E = SmallFarm(0.20);
    E.Advance(86400.0, {0.0, 3.0});
    EXPECT_LT(E.CellTheta(2, 2), 0.20);
    EXPECT_GT(E.CellTheta(2, 2), WiltingTheta(Silt()));
    // A hard surface sheds its water.
    FAcresFarmRuntime H = SmallFarm(0.20);
    H.AddPondM(36, 10, 0.005);
    H.Advance(3600.0, {0.0, 0.0});
    EXPECT_LT(H.Sample(36, 10, nullptr, 0.0).WaterDepthM, 1e-12);
}

TEST(SoilWater, InfiltrationAtItsCapacityAndTheCompactionFactor)
{
    // Infiltration capacity K_s (1 + 2 (1 - S_e)) (1 - 0.8 c) (Docs/SoilWater.md), c the compaction of the cell.
    // Silt loam at theta 0.15, theta_s(rho_f) = 0.430189: S_e = 0.083 / 0.363189 = 0.22853, factor 2.54294; K_s 6.5
    // mm/h = 1.80556e-6 m/s: 4.5914e-6 m/s, 60 s into the 0.3 m layer: +9.183e-4. A fully compacted cell takes 0.2 of it.
    FAcresFarmRuntime F;
    FFarmLayout L;
    L.Width = L.Height = 10;
    L.ClassAt = [](double, double) -> const FSoilClass* { return &Silt(); };
    L.InitialThetaAt = [](double, double) { return 0.15; };
    L.TrafficCompactionAt = [](double X, double) { return X < 20.0 ? 1.0 : 0.0; };
    std::string Error;
    ASSERT_TRUE(F.Init(L, Error)) << Error;
    F.AddPondM(10.0, 10.0, 0.01);
    F.AddPondM(30.0, 10.0, 0.01);
    F.Advance(60.0, {0.0, 0.0});
    const double Open = F.CellTheta(7, 2) - 0.15, Compacted = F.CellTheta(2, 2) - 0.15;
    EXPECT_NEAR(Open, 9.183e-4, 5e-7);
    EXPECT_NEAR(Compacted / Open, 0.2, 1e-4);
    // The water left the pond: 60 s x 4.5914e-6 m/s x 16 m^2.
    EXPECT_NEAR(0.16 - F.CellPondM3(7, 2), 60.0 * 4.5914e-6 * 16.0, 1e-7);
}

// ---- Saves ----------------------------------------------------------------------------------------------------------

TEST(FarmSave, RoundTripIsBitExact)
{
    FAcresFarmRuntime F = SmallFarm(0.22);
    F.Wheel(10.0, 10.0, 0.3, 0.2, 0.3, 0.6, 0.031);
    F.Till(30.0, 30.0, 0.0, 3.0, 3.0);
    F.Advance(600.0, {5.0, 2.0});
    const std::string Path = TempPath("farm-roundtrip");
    std::string Error;
    ASSERT_TRUE(F.Save(Path, Error)) << Error;
    FAcresFarmRuntime G = SmallFarm(0.30);
    ASSERT_TRUE(G.Load(Path, Error)) << Error;
    EXPECT_EQ(G.Serialize(), F.Serialize());
    EXPECT_EQ(G.Hash(), F.Hash());
    EXPECT_DOUBLE_EQ(G.Sample(10.0, 10.0, &Silt(), 1450).RutDepthM, F.Sample(10.0, 10.0, &Silt(), 1450).RutDepthM);
    EXPECT_TRUE(G.Sample(30.0, 30.0, &Silt(), 1450).bTilled);
    std::filesystem::remove(Path);
}

TEST(FarmSave, TruncatedCorruptOrForeignFilesAreRefusedAndTheStateIsKept)
{
    FAcresFarmRuntime F = SmallFarm(0.22);
    F.Wheel(10.0, 10.0, 0.0, 0.2, 0.3, 0.6, 0.03);
    const std::string Good = F.Serialize();
    FAcresFarmRuntime G = SmallFarm(0.30);
    const uint64_t Before = G.Hash();
    std::string Error;
    EXPECT_FALSE(G.Deserialize(Good.substr(0, Good.size() - 7), "farm.sav", Error));
    EXPECT_NE(Error.find("farm.sav: "), std::string::npos);
    EXPECT_NE(Error.find("truncated"), std::string::npos) << Error;
    EXPECT_EQ(G.Hash(), Before);
    std::string Corrupt = Good;
    Corrupt[Corrupt.size() / 2] ^= 0x5a;
    EXPECT_FALSE(G.Deserialize(Corrupt, "farm.sav", Error));
    EXPECT_NE(Error.find("checksum mismatch: the file is corrupt"), std::string::npos) << Error;
    EXPECT_EQ(G.Hash(), Before);
    EXPECT_FALSE(G.Deserialize("ACRESFRM", "farm.sav", Error));
    EXPECT_FALSE(G.Deserialize("hello world, not a save", "farm.sav", Error));
    EXPECT_NE(Error.find("not an Acres farm state"), std::string::npos);
    std::string Version = Good;
    Version[8] = 9;
    EXPECT_FALSE(G.Deserialize(Version, "farm.sav", Error));
    EXPECT_NE(Error.find("version 9"), std::string::npos) << Error;
    // A state of another map (another grid) is refused.
    FAcresFarmRuntime Other;
    FFarmLayout L;
    L.Width = 5;
    L.Height = 5;
    ASSERT_TRUE(Other.Init(L, Error));
    EXPECT_FALSE(G.Deserialize(Other.Serialize(), "farm.sav", Error));
    EXPECT_NE(Error.find("another map"), std::string::npos) << Error;
    EXPECT_EQ(G.Hash(), Before);
    // A missing file.
    EXPECT_FALSE(G.Load("/nonexistent/farm.sav", Error));
    EXPECT_NE(Error.find("/nonexistent/farm.sav: cannot open"), std::string::npos);
}

TEST(FarmSave, RutChunksOutOfKeyOrderAreRefused)
{
    // A save is canonical: its rut chunks in ascending key order. Two chunks swapped (the checksum made right again)
    // are refused with the reason, and the state is kept.
    FAcresFarmRuntime F = SmallFarm(0.22);
    F.Wheel(2.0, 2.0, 0.0, 0.2, 0.3, 0.6, 0.03);
    F.Wheel(30.0, 30.0, 0.0, 0.2, 0.3, 0.6, 0.03);
    std::string Bytes = F.Serialize();
    // Header 32 bytes; payload: 3 f64, 2 u32, u64, 3 x 100 f32, then the chunk count and the chunks of 552 bytes.
    const size_t CountAt = 32 + 40 + 3 * 100 * 4, ChunkBytes = 8 + 256 * 2 + 32;
    uint64_t Count = 0;
    std::memcpy(&Count, Bytes.data() + CountAt, 8);
    ASSERT_EQ(Count, 2u);
    std::string Swapped = Bytes;
    const size_t First = CountAt + 8;
    Swapped.replace(First, ChunkBytes, Bytes, First + ChunkBytes, ChunkBytes);
    Swapped.replace(First + ChunkBytes, ChunkBytes, Bytes, First, ChunkBytes);
    const uint64_t Sum = Fnv1a(Swapped.data() + 32, Swapped.size() - 32);
    std::memcpy(Swapped.data() + 24, &Sum, 8);
    FAcresFarmRuntime G = SmallFarm(0.30);
    const uint64_t Before = G.Hash();
    std::string Error;
    EXPECT_FALSE(G.Deserialize(Swapped, "farm.sav", Error));
    EXPECT_NE(Error.find("not in key order"), std::string::npos) << Error;
    EXPECT_EQ(G.Hash(), Before);
    // The same bytes in order load (the test's offsets are those of the format).
    EXPECT_TRUE(G.Deserialize(Bytes, "farm.sav", Error)) << Error;
}

TEST(FarmSave, ACrashInTheMiddleOfASaveLeavesTheLastGoodStateLoadable)
{
    const std::string Path = TempPath("farm-crash");
    FAcresFarmRuntime F = SmallFarm(0.22);
    std::string Error;
    ASSERT_TRUE(F.Save(Path, Error));
    const uint64_t First = F.Hash();
    // A child saves larger and larger states without end; it is killed at five moments.
    for (int Round = 0; Round < 5; ++Round)
    {
        const pid_t Child = ::fork();
        ASSERT_GE(Child, 0);
        if (Child == 0)
        {
            FAcresFarmRuntime Big = SmallFarm(0.22);
            for (int I = 0;; ++I)
            {
                Big.Wheel(1.0 + 0.01 * (I % 3000), 1.0 + 0.3 * (I / 3000 % 100), 0.0, 0.3, 0.3, 0.6, 0.03);
                std::string E;
                Big.Save(Path, E);
            }
        }
        ::usleep(static_cast<useconds_t>(20000 + 17000 * Round));
        ::kill(Child, SIGKILL);
        int Status = 0;
        ::waitpid(Child, &Status, 0);
        FAcresFarmRuntime G = SmallFarm(0.30);
        ASSERT_TRUE(G.Load(Path, Error)) << "round " << Round << ": " << Error;
        // Either the first state or a complete later one of the child (which has ruts).
        EXPECT_TRUE(G.Hash() == First || G.Ruts().ChunkCount() > 0) << "round " << Round;
    }
    std::filesystem::remove(Path);
    for (const auto& E : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
    {
        if (E.path().filename().string().rfind("acres-farm-crash", 0) == 0)
            std::filesystem::remove(E.path()); // temporary files of the killed writers
    }
}

TEST(FarmLayout, BadLayoutsAndAFullSizeFarm)
{
    FAcresFarmRuntime F;
    FFarmLayout L;
    std::string Error;
    EXPECT_FALSE(F.Init(L, Error));
    EXPECT_NE(Error.find("1 .. 50 million cells"), std::string::npos);
    L.Width = L.Height = 4;
    L.OriginXM = 1.0;
    EXPECT_FALSE(F.Init(L, Error));
    EXPECT_NE(Error.find("multiples of 4 m"), std::string::npos);
    // 1,400 acres (5.67 km^2) of 4 m cells: the water grid takes a few MB.
    FFarmLayout Big;
    Big.Width = Big.Height = 595;
    ASSERT_TRUE(F.Init(Big, Error));
    EXPECT_LT(F.MemoryBytes(), 10u << 20);
}

// Issue 25: the water laws of Advance at hand values (Docs/SoilWater.md, "Step": this project's design, the page Soil
// Water being unavailable). Silt loam: theta_r 0.067, theta_s(rho_f) 0.430189, K_s 6.5 mm/h (spec table).
TEST(SoilWater, DrainageEvaporationRainFilmAndRunoffAtHandValues)
{
    const double ThetaS = SaturatedThetaAtDensity(Silt(), Silt().FirmDensityKgM3), Ks = 6.5e-3 / 3600.0;
    // 4. Drainage above field capacity at Mualem's K(S_e), unit gradient: dtheta = K dt / 0.3 m (60 s, no rain).
    FAcresFarmRuntime Wet = SmallFarm(0.40);
    const double Th0 = Wet.CellTheta(2, 2);
    Wet.Advance(60.0, {0.0, 0.0});
    const double Se = (Th0 - 0.067) / (ThetaS - 0.067);
    EXPECT_NEAR(Wet.CellTheta(2, 2), Th0 - MualemConductivityMS(Se, Ks, 1.41) * 60.0 / 0.3, 1e-7);
    // 5. Evaporation between the wilting point and field capacity: E dt (theta - theta_wp) / (theta_fc - theta_wp)
    // from the 0.3 m layer: 3 mm/day for an hour is 0.125 mm at full rate. Below the wilting point: none.
    FAcresFarmRuntime Dry = SmallFarm(0.15);
    const double Th1 = Dry.CellTheta(2, 2);
    Dry.Advance(3600.0, {0.0, 3.0});
    const double Beta = (Th1 - WiltingTheta(Silt())) / (FieldCapacityTheta(Silt()) - WiltingTheta(Silt()));
    EXPECT_NEAR(Dry.CellTheta(2, 2), Th1 - 0.125e-3 * Beta / 0.3, 1e-7);
    FAcresFarmRuntime Wilted = SmallFarm(0.09);
    const double Th2 = Wilted.CellTheta(2, 2);
    Wilted.Advance(3600.0, {0.0, 3.0});
    EXPECT_EQ(Wilted.CellTheta(2, 2), Th2);
    // 1. Rain film, d(film)/dt = rain - film / 20 min, exactly integrated: 1 mm/h for 60 s from none gives
    // rain tau (1 - e^-0.05) = 1.6257e-5 m, which the sample reads as a share of the 0.5 mm film of full wetness.
    FAcresFarmRuntime Rained = SmallFarm(0.15);
    Rained.Advance(60.0, {1.0, 0.0});
    const double Film = 1e-3 / 3600.0 * 1200.0 * (1.0 - std::exp(-60.0 / 1200.0));
    EXPECT_NEAR(Rained.Sample(10.0, 10.0, &Silt(), Silt().FirmDensityKgM3).RainFilm, Film / 0.5e-3, 1e-6);
    // 6. A hard cell: ponded water runs off at 20 mm/h: 10 mm less 3.333 mm in 10 min, over 16 m^2.
    FAcresFarmRuntime Hard = SmallFarm(0.15);
    Hard.AddPondM(34.0, 10.0, 0.010);
    Hard.Advance(600.0, {0.0, 0.0});
    EXPECT_NEAR(Hard.CellPondM3(8, 2), (0.010 - 20e-3 / 3600.0 * 600.0) * 16.0, 1e-6);
}
