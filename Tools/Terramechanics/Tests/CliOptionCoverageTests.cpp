// The option coverage of the command line (issue 15): every option of every subcommand changes the output the way
// Docs/CliOptions.md ("the option coverage table") says, or is refused with a message naming it. One table-driven
// test per subcommand: each option is a case that runs the tool with a baseline and with the option and compares a
// number of its JSON or CSV (or looks for a file, or for the refusal). The options shown by other test files are
// named in the table; the rest are here. Every run writes only under TestOutDir("option-coverage").
#include "Plot.h"
#include "TestSupport.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Acres::Tests::FToolRun;

std::string Root() { return Acres::Tests::TestOutDir("option-coverage"); }

// A folder of its own for a case, so that a file it must (not) write is its own.
std::string CaseDir(const std::string& Name)
{
    std::string Safe;
    for (char C : Name)
        Safe += std::isalnum(static_cast<unsigned char>(C)) ? C : '_';
    const std::string D = Root() + "/" + Safe;
    fs::remove_all(D);
    fs::create_directories(D);
    return D;
}

std::string ReadAll(const std::string& Path)
{
    std::ifstream In(Path, std::ios::binary);
    std::ostringstream S;
    S << In.rdbuf();
    return S.str();
}

// The tool in Dir, stdout and stderr together (for refusals and messages).
FToolRun Tool(const std::string& Dir, const std::string& Args) { return Acres::Tests::RunTerramechanicsIn(Dir, Args); }

// The tool in the shared folder, stdout alone (the JSON object), parsed; cached, since baselines repeat.
nlohmann::json Json(const std::string& Args)
{
    static std::map<std::string, nlohmann::json> Cache;
    if (const auto It = Cache.find(Args); It != Cache.end())
        return It->second;
    const FToolRun R = Acres::Tests::RunToolInProcess(Args, Root(), Acres::Tests::EStderr::Discard);
    EXPECT_EQ(R.Status, 0) << Args << "\n" << R.Out;
    const nlohmann::json J = nlohmann::json::parse(R.Out, nullptr, false);
    EXPECT_FALSE(J.is_discarded()) << Args << ": not one JSON object\n" << R.Out;
    // No output prints inf or nan (a JSON number cannot hold them; nlohmann writes null).
    EXPECT_EQ(R.Out.find("null"), std::string::npos) << Args << "\n" << R.Out;
    return Cache[Args] = J.is_discarded() ? nlohmann::json::object() : J;
}

enum class EChange
{
    Up,      ///< the number (or the array's length) is larger with the option
    Down,    ///< smaller
    Differs  ///< different (a text, a hash, or a number with no documented direction)
};

const char* ChangeName(EChange C) { return C == EChange::Up ? "rise" : C == EChange::Down ? "fall" : "change"; }

// The value at a JSON pointer: a number, an array's length, or the value's text.
nlohmann::json At(const nlohmann::json& J, const std::string& Pointer)
{
    const nlohmann::json::json_pointer P(Pointer);
    if (!J.contains(P))
        return nullptr;
    const nlohmann::json& V = J.at(P);
    return V.is_array() ? nlohmann::json(V.size()) : V;
}

void ExpectChange(const std::string& What, const nlohmann::json& Base, const nlohmann::json& With, EChange Change)
{
    ASSERT_FALSE(Base.is_null()) << What << ": missing in the baseline";
    ASSERT_FALSE(With.is_null()) << What << ": missing with the option";
    const std::string Message = What + " should " + ChangeName(Change) + ": baseline " + Base.dump() + ", with the "
                                "option " + With.dump();
    if (Change == EChange::Differs || !Base.is_number() || !With.is_number())
    {
        EXPECT_NE(Base.dump(), With.dump()) << Message;
        return;
    }
    if (Change == EChange::Up)
        EXPECT_GT(With.get<double>(), Base.get<double>()) << Message;
    else
        EXPECT_LT(With.get<double>(), Base.get<double>()) << Message;
}

// An option's effect on a JSON output: Common + Baseline (the default, or another value of the option) against
// Common + With, the value at Pointer.
struct FEffect
{
    const char* Option;
    std::string Common, Baseline, With;
    std::string Pointer;
    EChange Change;
};

void CheckEffects(const std::vector<FEffect>& Cases)
{
    for (const FEffect& C : Cases)
    {
        SCOPED_TRACE(std::string(C.Option) + ": " + C.Common + " | " + C.Baseline + " | " + C.With);
        ExpectChange(std::string(C.Option) + " (" + C.Pointer + ")", At(Json(C.Common + " " + C.Baseline), C.Pointer),
                     At(Json(C.Common + " " + C.With), C.Pointer), C.Change);
    }
}

// An option that writes a file (or none): the tool in a folder of its own; the file there holds Contains.
struct FFileEffect
{
    const char* Option;
    std::string Args;
    std::string File;
    std::string Contains;  ///< "" : only that it exists (or not)
    bool bAbsent = false;  ///< the option stops the file being written
};

// A case that draws (--plot, --rut-map, --farm-map, --overlay) needs gnuplot (gnuplot-nox, installed by build.sh).
bool Draws(const std::string& Args)
{
    for (const char* Option : {"--plot", "--rut-map", "--farm-map", "--overlay"})
        if (Args.find(Option) != std::string::npos)
            return true;
    return false;
}

bool Drawable(const std::string& Args)
{
    if (!Draws(Args) || Acres::Tools::HaveGnuplot())
        return true;
    std::printf("  (skipped without gnuplot: %s)\n", Args.c_str());
    return false;
}

void CheckFiles(const std::vector<FFileEffect>& Cases)
{
    int N = 0;
    for (const FFileEffect& C : Cases)
    {
        SCOPED_TRACE(std::string(C.Option) + ": " + C.Args);
        if (!Drawable(C.Args))
            continue;
        const std::string Dir = CaseDir(std::string("file_") + std::to_string(N++) + "_" + C.Option);
        const FToolRun R = Tool(Dir, C.Args);
        EXPECT_EQ(R.Status, 0) << C.Option << ": " << C.Args << "\n" << R.Out;
        const std::string Path = Dir + "/" + C.File;
        if (C.bAbsent)
        {
            EXPECT_FALSE(fs::exists(Path)) << C.Option << ": " << C.File << " should not be written";
            continue;
        }
        ASSERT_TRUE(fs::exists(Path)) << C.Option << ": " << C.File << " should be written\n" << R.Out;
        EXPECT_GT(fs::file_size(Path), 0u) << C.Option << ": " << C.File << " is empty";
        const std::string Text = ReadAll(Path);
        if (!C.Contains.empty())
        {
            EXPECT_NE(Text.find(C.Contains), std::string::npos)
                << C.Option << ": " << C.File << " should hold \"" << C.Contains << "\"\n" << Text.substr(0, 2000);
        }
        if (C.File.size() > 4 && C.File.substr(C.File.size() - 4) != ".png" && C.File.substr(C.File.size() - 4) != ".sav")
        {
            // No field of a text output is inf or nan.
            std::string Field;
            for (const char Ch : Text + "\n")
            {
                if (Ch == ',' || Ch == ' ' || Ch == '\n' || Ch == '\t')
                {
                    for (const char* Bad : {"inf", "-inf", "nan", "-nan", "infinity"})
                        EXPECT_NE(Field, Bad) << C.Option << ": " << C.File << " holds " << Field;
                    Field.clear();
                }
                else
                    Field += static_cast<char>(std::tolower(static_cast<unsigned char>(Ch)));
            }
        }
    }
}

// An option refused (exit 2) with a message that names it and says why (Why).
struct FRefusal
{
    const char* Option;
    std::string Args;
    std::string Why;
};

void CheckRefusals(const std::vector<FRefusal>& Cases)
{
    const std::string Dir = CaseDir("refusals");
    for (const FRefusal& C : Cases)
    {
        const FToolRun R = Tool(Dir, C.Args);
        EXPECT_EQ(R.Status, 2) << C.Option << " should be refused: " << C.Args << "\n" << R.Out;
        EXPECT_NE(R.Out.find(C.Option), std::string::npos) << "the message should name " << C.Option << "\n" << R.Out;
        EXPECT_NE(R.Out.find(C.Why), std::string::npos) << C.Option << ": the message should say \"" << C.Why << "\"\n"
                                                        << R.Out;
    }
}

// The rows of a CSV ('#' lines skipped) as maps of column to text.
std::vector<std::map<std::string, std::string>> CsvRows(const std::string& Path)
{
    std::vector<std::map<std::string, std::string>> Rows;
    std::istringstream In(ReadAll(Path));
    std::vector<std::string> Header;
    for (std::string Line; std::getline(In, Line);)
    {
        if (Line.empty() || Line[0] == '#')
            continue;
        std::vector<std::string> Fields;
        std::stringstream S(Line);
        for (std::string F; std::getline(S, F, ',');)
            Fields.push_back(F);
        if (Header.empty())
        {
            Header = Fields;
            continue;
        }
        std::map<std::string, std::string> Row;
        for (size_t I = 0; I < Header.size() && I < Fields.size(); ++I)
            Row[Header[I]] = Fields[I];
        Rows.push_back(Row);
    }
    return Rows;
}

// A sweep as JSON for CheckEffects' comparisons: {"rows": N, "first": {column: number or text}}.
nlohmann::json SweepJson(const std::string& Args)
{
    static std::map<std::string, nlohmann::json> Cache;
    if (const auto It = Cache.find(Args); It != Cache.end())
        return It->second;
    const std::string Dir = Root();
    const std::string Csv = "sweep_" + std::to_string(Cache.size()) + ".csv";
    const FToolRun R = Tool(Dir, "sweep --quiet --csv " + Csv + " " + Args);
    EXPECT_EQ(R.Status, 0) << Args << "\n" << R.Out;
    const auto Rows = CsvRows(Dir + "/" + Csv);
    nlohmann::json J{{"rows", Rows.size()}};
    if (!Rows.empty())
        for (const auto& [Column, Text] : Rows.front())
        {
            char* End = nullptr;
            const double V = std::strtod(Text.c_str(), &End);
            J["first"][Column] = !Text.empty() && End && *End == '\0' ? nlohmann::json(V) : nlohmann::json(Text);
        }
    return Cache[Args] = J;
}

void CheckSweepEffects(const std::vector<FEffect>& Cases)
{
    for (const FEffect& C : Cases)
    {
        SCOPED_TRACE(std::string(C.Option) + ": sweep " + C.Common + " | " + C.Baseline + " | " + C.With);
        ExpectChange(std::string(C.Option) + " (" + C.Pointer + ")", At(SweepJson(C.Common + " " + C.Baseline), C.Pointer),
                     At(SweepJson(C.Common + " " + C.With), C.Pointer), C.Change);
    }
}

// The shipped tractor.json with a change, written under the test folder (for -VehicleConfig= and sweep --config).
std::string ChangedTractor(const std::string& Name, const std::function<void(nlohmann::json&)>& Change)
{
    nlohmann::json T = nlohmann::json::parse(ReadAll(Acres::Tests::RepoPath("Content/Simulation/tractor.json")));
    Change(T);
    const std::string Path = Root() + "/" + Name;
    std::ofstream(Path) << T.dump(2);
    return Path;
}
// The shipped tractor 1000 kg heavier.
std::string HeavyTractor()
{
    return ChangedTractor("heavy_tractor.json", [](nlohmann::json& T) {
        T["vehicle"]["mass_kg"] = T["vehicle"]["mass_kg"].get<double>() + 1000.0;
    });
}
} // namespace

TEST(CliOptionCoverage, SoilState)
{
    const std::string Base = "soil-state --class loam --theta 0.2 --json";
    CheckEffects({
        {"--class", "soil-state --theta 0.2 --json", "--class loam", "--class clay", "/kc", EChange::Differs},
        {"--theta", "soil-state --class loam --json", "--theta 0.15", "--theta 0.3", "/se", EChange::Up},
        {"--se", "soil-state --class loam --json", "--se 0.3", "--se 0.7", "/theta", EChange::Up},
        {"--wetness", Base, "", "--wetness 1", "/rubber_friction", EChange::Down},
        {"--root-cohesion-pa", Base, "", "--root-cohesion-pa 20000", "/cohesion_pa", EChange::Up},
        {"--density", Base, "", "--density 1.6", "/density", EChange::Up},
    });
    CheckFiles({
        {"--csv", "soil-state --class loam --theta 0.2 --csv s.csv", "s.csv", "cohesion_pa"},
        {"--csv (with --json)", "soil-state --class loam --theta 0.2 --json --csv s.csv", "s.csv", ",loam,"},
    });
    CheckRefusals({
        {"--se", "soil-state --class loam --theta 0.2 --se 0.5", "excludes"},
        {"--theta", "soil-state --class loam --theta 1.5", "0 .. 1"},
        {"--wetness", "soil-state --class loam --theta 0.2 --wetness 2", "0 .. 1"},
    });
}

TEST(CliOptionCoverage, SoilTable)
{
    const std::string Base = "soil-table --class loam --json";
    CheckEffects({
        {"--class", "soil-table --json", "--class loam", "--class clay", "/theta_wilting", EChange::Up},
        {"--density", Base, "", "--density 1.6", "/density_kg_m3", EChange::Up},
        {"--steps", Base, "", "--steps 4", "/rows", EChange::Down},
        {"-VehicleSoilClass=", "soil-table --json", "-VehicleSoilClass=loam", "-VehicleSoilClass=clay",
         "/theta_wilting", EChange::Up},
        {"-VehicleSoilTexture=", "soil-table --json", "-VehicleSoilTexture=coarse", "-VehicleSoilTexture=fine",
         "/theta_wilting", EChange::Up},
        {"--json", Base, "--steps 20", "--steps 20 --density 1.3", "/rows/20/cone_index_pa", EChange::Differs},
    });
    CheckFiles({
        {"--csv", "soil-table --class loam --steps 3 --csv t.csv", "t.csv", "theta,se,cohesion_pa"},
        {"--plot", "soil-table --class loam --plot t.png", "t.png", ""},
        {"--plot (data)", "soil-table --class loam --plot t.png", "t.png.dat", "cone_index_kpa"},
    });
    CheckRefusals({
        {"--steps", "soil-table --class loam --steps 0", "1 .. 1000"},
        {"--theta", "soil-table --class loam --theta 0.2", "--theta"},
    });
}

TEST(CliOptionCoverage, Tyre)
{
    const std::string Base = "tyre --class loam --theta 0.22 --load-n 15000 --radius-m 0.8 --width-m 0.5 "
                             "--inflation-kpa 100 --json";
    const std::string Tyre = "--radius-m 0.8 --width-m 0.5 --inflation-kpa 100";
    const std::string Soil = "tyre --class loam --theta 0.22 --json";
    CheckEffects({
        {"--class", "tyre --theta 0.22 --load-n 15000 --json " + Tyre, "--class loam", "--class clay",
         "/cone_index_pa", EChange::Differs},
        {"--theta", "tyre --class loam --load-n 15000 --json " + Tyre, "--theta 0.22", "--theta 0.3", "/cone_index_pa",
         EChange::Down},
        {"--density", Base, "", "--density 1.55", "/cone_index_pa", EChange::Up},
        {"--load-n", Soil + " " + Tyre, "--load-n 15000", "--load-n 25000", "/contact_length_m", EChange::Up},
        {"--radius-m", Soil + " --load-n 15000 --width-m 0.5 --inflation-kpa 100", "--radius-m 0.8", "--radius-m 0.95",
         "/contact_length_m", EChange::Up},
        {"--width-m", Soil + " --load-n 15000 --radius-m 0.8 --inflation-kpa 100", "--width-m 0.5", "--width-m 0.7",
         "/pressure_pa", EChange::Down},
        {"--inflation-kpa", Soil + " --load-n 15000 --radius-m 0.8 --width-m 0.5", "--inflation-kpa 100",
         "--inflation-kpa 200", "/hard_deflection_m", EChange::Down},
        {"-VehicleSoilClass=", "tyre --theta 0.22 --load-n 15000 --json " + Tyre, "-VehicleSoilClass=loam",
         "-VehicleSoilClass=clay", "/cone_index_pa", EChange::Differs},
        {"-VehicleSoilTexture=", "tyre --theta 0.22 --load-n 15000 --json " + Tyre, "-VehicleSoilTexture=medium",
         "-VehicleSoilTexture=coarse", "/cone_index_pa", EChange::Differs},
        {"--vehicle", Soil + " --load-n 3000 --axle rear", "--vehicle maxxum", "--vehicle polaris",
         "/contact_length_m", EChange::Differs},
        {"--axle", Soil + " --load-n 15000 --vehicle maxxum", "--axle rear", "--axle front", "/contact_length_m",
         EChange::Differs},
        {"--carcass-kpa", Base, "", "--carcass-kpa 60", "/hard_deflection_m", EChange::Down},
        {"--aspect-ratio", Base, "", "--aspect-ratio 0.85", "/rolling_coefficient", EChange::Down},
        {"--lug-height-m", Base, "", "--lug-height-m 0.07", "/lug_embedding", EChange::Differs},
        {"--lug-area-ratio", Base, "", "--lug-area-ratio 0.45", "/shear_capacity_n", EChange::Differs},
        {"--tread-k-m", Base, "", "--tread-k-m 0.04", "/traction_ratios/0", EChange::Down},
        {"--hysteresis", Base, "", "--hysteresis 0.5", "/rolling_coefficient", EChange::Up},
        {"--max-sinkage-m", Base, "", "--max-sinkage-m 0.01", "/wheel_depth_m", EChange::Down},
        {"--rut-m", Base, "", "--rut-m 0.05", "/density", EChange::Up},
        {"--slip-lag", Base, "", "--slip-lag 0.4", "/slip_sinkage_m", EChange::Up},
        {"--wetness", Base, "", "--wetness 1", "/interface_capacity_n", EChange::Down},
        {"--root-cohesion-pa", Base, "", "--root-cohesion-pa 30000", "/soil_capacity_n", EChange::Up},
    });
    CheckFiles({
        {"--csv", Base + " --csv t.csv", "t.csv", "slip,traction_ratio,brixius_net_traction_ratio\n0.05,"},
        {"--plot", Base + " --plot t.png", "t.png", ""},
    });
    CheckRefusals({
        {"--axle", "tyre --class loam --theta 0.22 --load-n 15000 --radius-m 0.8 --width-m 0.5 --inflation-kpa 100 "
                   "--axle front",
         "give --vehicle"},
        {"--slip-lag", Base + " --slip-lag 0.95", "0.9"},
        {"-VehicleSurface=", Base + " -VehicleSurface=mud", "does not use"},
    });
}

TEST(CliOptionCoverage, Hard)
{
    const std::string Base = "hard --surface asphalt --json";
    const std::string Slippery = ChangedTractor("slippery_asphalt.json", [](nlohmann::json& T) {
        T["surfaces"]["asphalt"]["friction"] = 0.4;
    });
    CheckEffects({
        {"--surface", "hard --json", "--surface asphalt", "--surface gravel", "/friction", EChange::Down},
        {"--wetness", Base, "", "--wetness 1", "/friction", EChange::Down},
        {"--load-n", Base, "", "--load-n 20000", "/curve/20/force_n", EChange::Up},
        {"-VehicleConfig=", Base, "", "-VehicleConfig=" + Slippery, "/dry_friction", EChange::Down},
    });
    CheckFiles({
        {"--csv", "hard --surface asphalt --csv h.csv", "h.csv", "slip,force_n,force_over_mu_n\n0,0,"},
        {"--plot", "hard --surface asphalt --plot h.png", "h.png", ""},
    });
    CheckRefusals({
        {"--surface", "hard --surface mud", "asphalt, concrete or gravel"},
        {"-VehicleSoilTexture=", "hard --surface asphalt -VehicleSoilTexture=fine", "does not use"},
    });
}

TEST(CliOptionCoverage, Drawbar)
{
    const std::string Stand = "drawbar --no-plot --csv db.csv --json";
    const std::string Base = Stand + " --slips 0.15";
    const std::string Pull = "drawbar --mode set-pull --pulls 0.2 --no-plot --csv dp.csv --json";
    CheckEffects({
        {"--vehicle", Base, "", "--vehicle polaris", "/mass_kg", EChange::Down},
        {"--surface", Base, "", "--surface concrete", "/points/0/pull_n", EChange::Up},
        {"--class", Base, "", "--class clay", "/cone_index_pa", EChange::Differs},
        {"--condition", Base, "", "--condition wet", "/theta", EChange::Up},
        {"--theta", Base, "", "--theta 0.32", "/theta", EChange::Up},
        {"--density", Base, "", "--density 1.6", "/density_kg_m3", EChange::Up},
        {"--wetness", "drawbar --surface asphalt --slips 0.15 --no-plot --csv dw.csv --json", "", "--wetness 1",
         "/points/0/pull_n", EChange::Down},
        {"--inflation-kpa", Base, "", "--inflation-kpa 200", "/points/0/rear_sinkage_m", EChange::Up},
        {"--ballast-kg", Base, "", "--ballast-kg 800", "/points/0/rear_load_n", EChange::Up},
        {"--axle-loads-n", Base, "", "--axle-loads-n 40000,70000", "/points/0/rear_load_n", EChange::Up},
        {"--mode", Stand, "--slips 0.15", "--mode set-pull --pulls 0.2", "/mode", EChange::Differs},
        {"--slips", Stand, "--slips 0.15", "--slips 0.1,0.2", "/points", EChange::Up},
        {"--pulls", "drawbar --mode set-pull --no-plot --csv dp.csv --json", "--pulls 0.2", "--pulls 0.4",
         "/points/0/pull_n", EChange::Up},
        {"--gear", Pull, "", "--gear 2", "/points/0/speed_result_m_s", EChange::Down},
        {"--stall-slip", Pull, "", "--stall-slip 0.01", "/points/0/held", EChange::Down},
        {"--slope-pct", Base, "", "--slope-pct 8", "/points/0/pull_n", EChange::Down},
        {"--ruts", Base, "", "--ruts", "/points/0/rear_sinkage_m", EChange::Differs},
        {"--dt", Base, "", "--dt 1/240", "/points/0/steps", EChange::Differs},
        {"--speed", Base, "", "--speed 4", "/points/0/speed_result_m_s", EChange::Up},
        // A CVT in set-pull holds the set speed (VehicleBench RunSetPull).
        {"--speed", "drawbar --vehicle polaris --mode set-pull --pulls 0.2 --no-plot --csv dq.csv --json", "",
         "--speed 4", "/points/0/speed_result_m_s", EChange::Up},
        {"--csv", "drawbar --slips 0.15 --no-plot --json", "--csv db.csv", "--csv other.csv", "/csv", EChange::Differs},
        {"-VehicleConfig=", Base, "", "-VehicleConfig=" + HeavyTractor(), "/mass_kg", EChange::Up},
    });
    CheckFiles({
        {"--csv", "drawbar --slips 0.15 --no-plot --csv d.csv", "d.csv", "slip,pull_n,net_traction_ratio"},
        {"--plot", "drawbar --slips 0.15 --plot d.png", "d.png", ""},
        {"--no-plot", "drawbar --slips 0.15 --no-plot", "out/drawbar_maxxum_loam_firm_slips0.15.png", "", true},
        {"--json", "drawbar --slips 0.15 --no-plot --json --csv d.csv", "d.csv", "0.15"},
    });
    // --overlay: two runs on one chart.
    if (Drawable("--overlay"))
    {
        const std::string Dir = CaseDir("drawbar_overlay");
        ASSERT_EQ(Tool(Dir, "drawbar --slips 0.1,0.2 --no-plot --csv a.csv").Status, 0);
        ASSERT_EQ(Tool(Dir, "drawbar --slips 0.1,0.2 --inflation-kpa 160 --no-plot --csv b.csv").Status, 0);
        const FToolRun R = Tool(Dir, "drawbar --overlay a.csv,b.csv --plot ab.png");
        EXPECT_EQ(R.Status, 0) << R.Out;
        EXPECT_TRUE(fs::exists(Dir + "/ab.png")) << "--overlay: the chart\n" << R.Out;
        // The data: a slip and a net traction ratio per run, two rows of numbers.
        std::istringstream Data(ReadAll(Dir + "/ab.png.dat"));
        int Rows = 0;
        for (std::string Line; std::getline(Data, Line);)
            if (!Line.empty() && Line[0] != '#')
            {
                ++Rows;
                std::istringstream Words(Line);
                double V = 0.0;
                int Numbers = 0;
                while (Words >> V)
                    ++Numbers;
                EXPECT_EQ(Numbers, 4) << "--overlay: a slip and a ratio of each of the two runs: " << Line;
            }
        EXPECT_EQ(Rows, 2) << "--overlay: the two slips";
    }
    CheckRefusals({
        {"--gear", "drawbar --slips 0.15 --no-plot --gear 2", "set-slip sets the wheel speeds"},
        {"--pulls", "drawbar --no-plot --pulls 0.2", "set-slip sets the slips"},
        {"--slips", "drawbar --mode set-pull --no-plot --slips 0.2", "set-pull sets the pulls"},
        {"--speed", "drawbar --mode set-pull --pulls 0.2 --no-plot --speed 3", "the speed follows from the gear"},
        {"--class", "drawbar --overlay a.csv --plot x.png --class clay", "the overlay only plots"},
        {"--no-plot", "drawbar --slips 0.15 --no-plot --plot x.png", "one asks for the plot"},
        {"--mode", "drawbar --mode sideways --no-plot", "set-slip or set-pull"},
        {"--ruts", "drawbar --surface asphalt --slips 0.15 --no-plot --ruts", "takes no ruts"},
        {"--gear", "drawbar --vehicle polaris --mode set-pull --pulls 0.1 --no-plot --gear 2", "has a CVT and no gears"},
        {"--stall-slip", "drawbar --slips 0.15 --no-plot --stall-slip 0.2", "the stall limit judges a measured one"},
    });
}

TEST(CliOptionCoverage, Sweep)
{
    const std::string Base = "--slips 0.15";
    const std::string Pull = "--mode set-pull --pulls 0.2";
    const std::string Heavy = HeavyTractor();
    CheckSweepEffects({
        {"--vehicle", Base, "", "--vehicle polaris", "/first/mass_kg", EChange::Down},
        {"--config", Base, "", "--config " + Heavy, "/first/mass_kg", EChange::Up},
        {"--surface", Base, "", "--surface concrete", "/first/pull_n", EChange::Up},
        {"--class", Base, "", "--class clay", "/first/soil_class", EChange::Differs},
        {"--condition", Base, "", "--condition wet", "/first/soil_theta", EChange::Up},
        {"--theta", Base, "", "--theta 0.32", "/first/soil_theta", EChange::Up},
        {"--density", Base, "", "--density 1.6", "/first/density_kg_m3", EChange::Up},
        {"--wetness", "--surface asphalt --slips 0.15", "", "--wetness 1", "/first/pull_n", EChange::Down},
        {"--inflation-kpa", Base, "", "--inflation-kpa 200", "/first/tyre_rear_inflation_kpa", EChange::Up},
        {"--front-inflation-kpa", Base, "", "--front-inflation-kpa 200", "/first/tyre_front_inflation_kpa", EChange::Up},
        {"--rear-inflation-kpa", Base, "", "--rear-inflation-kpa 200", "/first/tyre_rear_inflation_kpa", EChange::Up},
        {"--ballast-kg", Base, "", "--ballast-kg 800", "/first/mass_kg", EChange::Up},
        {"--speed", Base, "", "--speed 4", "/first/speed_result_m_s", EChange::Up},
        {"--slope-pct", Base, "", "--slope-pct 8", "/first/pull_n", EChange::Down},
        {"--mode", "", Base, Pull, "/first/set_pull_ratio", EChange::Differs},
        {"--gear", Pull, "", "--gear 2", "/first/speed_result_m_s", EChange::Down},
        {"--dt", Base, "", "--dt 0.004", "/first/steps", EChange::Differs},
        {"--slips", "", Base, "--slips 0.1,0.2", "/rows", EChange::Up},
        {"--pulls", "--mode set-pull", "--pulls 0.2", "--pulls 0.2,0.3", "/rows", EChange::Up},
        {"--shard", "--slips 0.1,0.2,0.3", "", "--shard 1/2", "/rows", EChange::Down},
        {"-VehicleConfig=", Base, "", "-VehicleConfig=" + Heavy, "/first/mass_kg", EChange::Up},
        {"-VehicleSoilClass=", Base, "", "-VehicleSoilClass=clay", "/first/soil_class", EChange::Differs},
        {"-VehicleSoilTexture=", Base, "", "-VehicleSoilTexture=coarse", "/first/soil_class", EChange::Differs},
        {"-VehicleSurface=", Base, "", "-VehicleSurface=concrete", "/first/pull_n", EChange::Up},
    });
    {
        const std::string Dir = CaseDir("sweep_spec");
        std::ofstream(Dir + "/spec.json") << R"({"class": ["loam", "clay"], "slips": [0.15]})";
        const FToolRun R = Tool(Dir, "sweep --quiet --spec spec.json --csv s.csv");
        EXPECT_EQ(R.Status, 0) << R.Out;
        EXPECT_EQ(CsvRows(Dir + "/s.csv").size(), 2u) << "--spec: the two classes of the file";
        // --jobs: the rows are the same; the line says how many threads ran them.
        const FToolRun J = Tool(Dir, "sweep --quiet --spec spec.json --csv j.csv --jobs 2");
        EXPECT_NE(J.Out.find("with 2 jobs"), std::string::npos) << "--jobs\n" << J.Out;
        EXPECT_EQ(ReadAll(Dir + "/s.csv"), ReadAll(Dir + "/j.csv")) << "--jobs changes no row";
        // --quiet: no progress lines on stderr.
        const FToolRun Loud = Tool(Dir, "sweep --spec spec.json --csv l.csv");
        EXPECT_NE(Loud.Out.find("sweep: 2/2 points"), std::string::npos) << Loud.Out;
        EXPECT_EQ(R.Out.find("sweep: "), std::string::npos) << "--quiet\n" << R.Out;
    }
    CheckFiles({{"--csv", "sweep --quiet --slips 0.15 --csv x/s.csv", "x/s.csv", "point,vehicle,config"}});
    CheckRefusals({
        {"--gear", "sweep --quiet --slips 0.15 --gear 2", "only with --mode set-pull"},
        {"--pulls", "sweep --quiet --pulls 0.2", "only with --mode set-pull"},
        {"--speed", "sweep --quiet --mode set-pull --pulls 0.2 --speed 3", "only for --vehicle polaris"},
        {"--gear", "sweep --quiet --vehicle polaris --mode set-pull --pulls 0.2 --gear 2", "has a CVT and no gears"},
        {"--jobs", "sweep --quiet --jobs 0", "1 .. 256"},
        {"--shard", "sweep --quiet --shard 3/2", "--shard"},
        {"--spec", "sweep --quiet --spec nothere.json", "cannot open"},
        {"-VehicleSoilClass=", "sweep --quiet --slips 0.15 -VehicleSoilClass=auto", "no map position"},
        {"-VehicleSurface=", "sweep --quiet --slips 0.15 -VehicleSurface=mapped", "the stand has no map"},
        {"-VehicleSurface=", "sweep-merge --csv m.csv a.csv -VehicleSurface=mud", "sweep-merge does not use"},
        {"--csv", "sweep-merge a.csv", "--csv is required"},
    });
}

TEST(CliOptionCoverage, Drive)
{
    // 5 s of simulated driving (the wheels' means start after 4 s): each option below acts within it.
    const std::string Base = "drive --max-time 5 --no-log --no-rut-map --json";
    const std::string Route = Root() + "/short_route.csv";
    std::ofstream(Route) << "x,y\n60,500\n300,500\n";
    CheckEffects({
        {"--vehicle", Base, "", "--vehicle polaris", "/wheels/0/load_n", EChange::Down},
        {"--route", Base, "", "--route " + Route, "/route_length_m", EChange::Differs},
        {"--surface", Base, "", "--surface asphalt", "/wheels/2/sinkage_m", EChange::Down},
        {"--speed", Base, "", "--speed 3", "/distance_m", EChange::Up},
        {"--gear", Base, "", "--gear 6", "/state_hash", EChange::Differs},
        {"--dt", Base, "", "--dt 1/240", "/state_hash", EChange::Differs},
        {"--max-time", "drive --no-log --no-rut-map --json", "--max-time 6", "--max-time 5", "/time_s", EChange::Down},
        {"--step", Base, "", "--step reference", "/step", EChange::Differs},
        {"--engine", Base, "", "--engine bullet", "/engine", EChange::Differs},
        {"--terrain", Base + " --engine bullet", "", "--terrain tilted:0,15", "/wheels/1/load_n", EChange::Up},
        {"--no-farm", Base, "", "--no-farm", "/state_hash", EChange::Differs},
        {"--theta", Base, "", "--theta 0.33", "/wheels/2/theta", EChange::Up},
        {"--condition", Base, "", "--condition wet", "/wheels/2/theta", EChange::Up},
        {"--rain-before-h", Base, "", "--rain-before-h 6", "/wheels/2/theta", EChange::Up},
        {"--rain-before-mm-h", Base + " --rain-before-h 2", "", "--rain-before-mm-h 20", "/wheels/2/theta", EChange::Up},
        {"--rain-mm-h", Base, "", "--rain-mm-h 200", "/state_hash", EChange::Differs},
        {"--drawbar-n", Base, "", "--drawbar-n 25000", "/wheels/2/slip", EChange::Up},
        {"--till", Base, "", "--till", "/state_hash", EChange::Differs},
        {"--till-width-m", Base + " --till", "", "--till-width-m 6", "/state_hash", EChange::Differs},
        {"--field-texture-preset", Base, "", "--field-texture-preset F21=clay", "/wheels/2/cone_index_pa",
         EChange::Differs},
        {"--field-custom-soil", Base, "", "--field-custom-soil F21=0.2", "/wheels/2/cone_index_pa", EChange::Differs},
    });
    // --scenario f21 is the default and the only scenario (--route compares another route with it). A saved state
    // loads:
    {
        const std::string Dir = CaseDir("drive_farm_state");
        ASSERT_EQ(Tool(Dir, "drive --max-time 1 --no-log --no-rut-map --condition wet --save-farm-state wet.sav").Status,
                  0);
        EXPECT_GT(Json(Base + " --farm-state " + Dir + "/wet.sav")["wheels"][2]["theta"].get<double>(),
                  Json(Base)["wheels"][2]["theta"].get<double>())
            << "--farm-state: the wet field of the saved state";
    }
    // --log-hz: the rows of the session log per second.
    {
        const std::string Dir = CaseDir("drive_log_hz");
        ASSERT_EQ(Tool(Dir, "drive --max-time 2 --no-rut-map --csv a.csv").Status, 0);
        ASSERT_EQ(Tool(Dir, "drive --max-time 2 --no-rut-map --csv b.csv --log-hz 20").Status, 0);
        EXPECT_GT(CsvRows(Dir + "/b.csv").size(), CsvRows(Dir + "/a.csv").size()) << "--log-hz 20 writes more rows";
    }
    // --rut-scale-cm: the colour scale of the maps (0 .. S cm, named in the rut map's title).
    if (Drawable("--plot"))
    {
        const std::string Dir = CaseDir("drive_rut_scale");
        ASSERT_EQ(Tool(Dir, "drive --max-time 3 --no-log --plot a.png").Status, 0);
        ASSERT_EQ(Tool(Dir, "drive --max-time 3 --no-log --plot b.png --rut-scale-cm 20").Status, 0);
        const std::string A = ReadAll(Dir + "/a.png"), B = ReadAll(Dir + "/b.png");
        EXPECT_FALSE(A.empty());
        EXPECT_TRUE(A != B) << "--rut-scale-cm 20: the rut map should change (its colour scale and title)";
        EXPECT_TRUE(ReadAll(Dir + "/a.png.dat") == ReadAll(Dir + "/b.png.dat")) << "the ruts themselves are the same";
    }
    CheckFiles({
        {"--csv", "drive --max-time 1 --no-rut-map --csv s.csv", "s.csv", "time_s,wheel,x_m"},
        {"--log", "drive --max-time 1 --no-rut-map --log s.csv", "s.csv", "time_s,wheel,x_m"},
        {"--no-log", "drive --max-time 1 --no-rut-map --no-log", "out/drive_f21_maxxum_session.csv", "", true},
        {"--plot", "drive --max-time 3 --no-log --plot r.png", "r.png", ""},
        {"--rut-map", "drive --max-time 3 --no-log --rut-map r.png", "r.png.dat", "rut_cm"},
        {"--no-rut-map", "drive --max-time 1 --no-log --no-rut-map", "out/drive_f21_maxxum_ruts.png", "", true},
        {"--farm-map", "drive --max-time 1 --no-log --no-rut-map --farm-map water", "out/drive_f21_maxxum_farm_water.png",
         ""},
        {"--farm-map-plot", "drive --max-time 1 --no-log --no-rut-map --farm-map density --farm-map-plot m.png",
         "m.png.dat", "density_mg_m3"},
        {"--save-farm-state", "drive --max-time 1 --no-log --no-rut-map --save-farm-state f.sav", "f.sav", ""},
        {"--json", "drive --max-time 1 --no-rut-map --json --csv s.csv", "s.csv", "time_s"},
        {"--engine", "drive --max-time 1 --no-rut-map --engine bullet --csv s.csv", "s.csv",
         "speed_m_s,roll_deg,pitch_deg\n"}, // the Bullet host's session log gains the body's roll and pitch
    });
    CheckRefusals({
        {"--map", "drive --max-time 1 --no-log --no-rut-map --map nothere", "nothere"},
        {"--scenario", "drive --scenario f99", "valid scenarios: f21"},
        {"--log-hz", "drive --max-time 1 --no-rut-map --no-log --log-hz 20", "--no-log asks for none"},
        {"--rut-scale-cm", "drive --max-time 1 --no-log --no-rut-map --rut-scale-cm 9", "none is drawn"},
        {"--rut-scale-cm", "drive --max-time 1 --no-log --no-rut-map --farm-map water --rut-scale-cm 9",
         "none is drawn"},
        {"--surface", "-VehicleSurface=mud drive --max-time 1 --no-log --no-rut-map --surface asphalt", "disagree"},
        {"--step", "drive --step slow", "fast, reference"},
        {"--engine", "drive --engine chaos", "valid: headless, bullet"},
        {"--terrain", "drive --terrain tilted:0,15", "--engine bullet"},
        {"--terrain", "drive --engine bullet --terrain tilted:80,0", "-60 .. 60"},
        {"--rain-before-mm-h", "drive --rain-before-mm-h 9", "say how long it rained"},
        {"--till-width-m", "drive --till-width-m 3", "without --till"},
        {"--farm-map-plot", "drive --farm-map-plot m.png", "say which map"},
        {"--field-texture-preset", "drive --field-texture-preset F21", "FIELD=VALUE"},
        {"--field-custom-soil", "drive --field-custom-soil F21=wet", "wilting point"},
    });
}

TEST(CliOptionCoverage, Calibrate)
{
    const std::string Out = Root() + "/calibrate";
    // The study's arguments without one option (each case gives its own two values of it).
    const std::vector<std::pair<std::string, std::string>> Study = {
        {"--states", "field_capacity"}, {"--pulls-kn", "8"},       {"--run-s", "6"},
        {"--average-s", "3"},           {"--loads-kn", "17.12"},   {"--ratios", "0.25"},
        {"--criterion-pp", "100"},      {"--out", Out}};
    auto Without = [&Study](const std::string& Option) {
        std::string Args = "calibrate --json";
        for (const auto& Pair : Study)
            if (Pair.first != Option)
                Args += " " + Pair.first + " " + Pair.second;
        return Args;
    };
    const std::string Base = Without("");
    CheckEffects({
        {"--field", Base, "", "--field F66", "/runs/0/game_rear_slip", EChange::Differs},
        {"--states", Without("--states"), "--states field_capacity", "--states field_capacity,wet", "/runs",
         EChange::Up},
        {"--pulls-kn", Without("--pulls-kn"), "--pulls-kn 8", "--pulls-kn 12", "/runs/0/stand_rear_slip", EChange::Up},
        {"--gear", Base, "", "--gear 4", "/runs/0/stand_rear_slip", EChange::Differs},
        {"--run-s", Without("--run-s"), "--run-s 6", "--run-s 8", "/runs/0/game_rear_slip", EChange::Differs},
        {"--average-s", Without("--average-s"), "--average-s 3", "--average-s 2", "/runs/0/game_rear_slip",
         EChange::Differs},
        {"--criterion-pp", Without("--criterion-pp"), "--criterion-pp 100", "--criterion-pp 60", "/criterion_pp",
         EChange::Down},
        {"--out", Without("--out"), "--out " + Out, "--out " + Out + "2", "/out", EChange::Differs},
        {"--earlier-passes", Without("--states") + " --states compacted", "", "--earlier-passes 1",
         "/runs/0/game_rear_slip", EChange::Differs},
        {"--earlier-pull-kn", Without("--states") + " --states compacted --earlier-passes 1", "",
         "--earlier-pull-kn 5", "/runs/0/game_rear_slip", EChange::Differs},
        {"-VehicleSoilClass=", Base, "", "-VehicleSoilClass=clay", "/class", EChange::Differs},
        {"-VehicleSoilTexture=", Base, "", "-VehicleSoilTexture=coarse", "/class", EChange::Differs},
    });
    // The report: --table-pull-kn, --loads-kn and --ratios choose its tables' rows.
    {
        const std::string Dir = CaseDir("calibrate_report");
        const FToolRun R = Tool(Dir, "calibrate --states field_capacity --pulls-kn 8,12 --table-pull-kn 12 --run-s 6 "
                                     "--average-s 3 --loads-kn 17.12,33 --ratios 0.2,0.3 --criterion-pp 100 --out r");
        ASSERT_EQ(R.Status, 0) << R.Out;
        const std::string Md = ReadAll(Dir + "/r/soil_weather_results.md");
        EXPECT_NE(Md.find("## Results at a pull of 12 kN"), std::string::npos) << "--table-pull-kn\n" << Md;
        EXPECT_NE(Md.find("| 33.00 | 0.30 |"), std::string::npos) << "--loads-kn, --ratios\n" << Md;
        EXPECT_NE(Md.find("| 17.12 | 0.20 |"), std::string::npos) << "--loads-kn, --ratios\n" << Md;
    }
    // --csv and --plot: the results table and the criterion chart also where the user asks.
    const std::string Quick = "calibrate --states field_capacity --pulls-kn 8 --run-s 6 --average-s 3 "
                              "--loads-kn 17.12 --ratios 0.25 --criterion-pp 100 --out r";
    CheckFiles({{"--csv", Quick + " --csv mine/results.csv", "mine/results.csv", "state,pull_n,game_rear_slip"},
                {"--plot", Quick + " --plot mine.png", "mine.png", ""}});
    CheckRefusals({
        {"--earlier-passes", "calibrate --states wet --earlier-passes 2", "without the state compacted"},
        {"--earlier-pull-kn", "calibrate --states wet --earlier-pull-kn 5", "without the state compacted"},
        {"--table-pull-kn", "calibrate --pulls-kn 4,8 --table-pull-kn 12", "one of --pulls-kn"},
        {"--vehicle", "calibrate --vehicle tractor9", "tractor9"},
        {"--states", "calibrate --states muddy", "valid states"},
        {"--gear", "calibrate --vehicle polaris --gear 2", "has a CVT and no gears"},
    });
}
