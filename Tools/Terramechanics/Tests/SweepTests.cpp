// Tests of `terramechanics sweep` and `sweep-merge` (issue 16): the grid, the tidy CSV, the shards that merge into
// the unsharded file byte for byte, GNU parallel running the shards, and the Slurm script's shard arithmetic.
#include "SweepGrid.h"
#include "TestSupport.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sstream>
#include <string>
#include <sys/wait.h>

using namespace Acres;

namespace
{
using FRun = Acres::Tests::FToolRun;

// Runs a command line (fixed text of the test, no user input); stdout and stderr together.
FRun Tool(const std::string& Args) { return Acres::Tests::RunTerramechanics(Args); }

std::string Slurp(const std::string& Path)
{
    std::ifstream In(Path, std::ios::binary);
    std::stringstream S;
    S << In.rdbuf();
    return S.str();
}

std::string Dir()
{
    const std::string D = Acres::Tests::TestOutDir("sweep");
    std::filesystem::create_directories(D);
    return D;
}

std::vector<std::string> Lines(const std::string& Text)
{
    std::vector<std::string> L;
    std::stringstream S(Text);
    for (std::string Line; std::getline(S, Line);)
        L.push_back(Line);
    return L;
}

std::vector<std::string> Fields(const std::string& Line)
{
    std::vector<std::string> F;
    std::stringstream S(Line);
    for (std::string Item; std::getline(S, Item, ',');)
        F.push_back(Item);
    if (!Line.empty() && Line.back() == ',')
        F.emplace_back();
    return F;
}

const std::string Grid = "--class loam,clay --condition firm,wet --inflation-kpa 80,160 --slips 0.1,0.2 --quiet";
} // namespace

TEST(Sweep, GridIsTheProductOfTheListsWithOneRowPerPoint)
{
    const std::string Csv = Dir() + "/all.csv";
    const FRun R = Tool("sweep " + Grid + " --csv " + Csv);
    ASSERT_EQ(R.Status, 0) << R.Out;
    const std::vector<std::string> L = Lines(Slurp(Csv));
    ASSERT_GE(L.size(), 5u);
    EXPECT_EQ(L[0].rfind("# terramechanics sweep, version ", 0), 0u) << L[0];
    EXPECT_EQ(L[1].rfind("# git commit: ", 0), 0u) << L[1];
    EXPECT_EQ(L[2], "# command: terramechanics sweep " + Grid.substr(0, Grid.size() - 8)) << L[2];
    EXPECT_EQ(L[3], "# points: 16");
    EXPECT_EQ(L[4], Tools::SweepHeader());
    ASSERT_EQ(L.size(), 5u + 16u); // 2 classes x 2 conditions x 2 inflations x 2 slips
    const std::vector<std::string> Header = Fields(L[4]);
    auto Column = [&Header](const std::string& Name) {
        return static_cast<size_t>(std::find(Header.begin(), Header.end(), Name) - Header.begin());
    };
    // The last list runs fastest: the slips, then the inflations, then the grounds (class x condition).
    const std::vector<std::string> First = Fields(L[5]), Second = Fields(L[6]), Third = Fields(L[7]), Last = Fields(L[20]);
    ASSERT_EQ(First.size(), Header.size());
    EXPECT_EQ(First[Column("point")], "0");
    EXPECT_EQ(First[Column("class")], "loam");
    EXPECT_EQ(First[Column("condition")], "firm");
    EXPECT_EQ(First[Column("set_slip")], "0.1");
    EXPECT_EQ(Second[Column("set_slip")], "0.2");
    EXPECT_EQ(First[Column("tyre_rear_inflation_kpa")], "80");
    EXPECT_EQ(Third[Column("tyre_rear_inflation_kpa")], "160");
    EXPECT_EQ(Last[Column("class")], "clay");
    EXPECT_EQ(Last[Column("condition")], "wet");
    EXPECT_EQ(Last[Column("point")], "15");
    // Higher inflation on firm loam: a longer flatter footprint is lost, the pull at 20 % slip falls.
    EXPECT_LT(std::stod(Fields(L[8])[Column("net_traction_ratio")]), std::stod(Second[Column("net_traction_ratio")]));
    // The progress line: points done, points/s and the time left.
    const FRun P = Tool("sweep --slips 0.1,0.2 --csv " + Dir() + "/p.csv");
    EXPECT_NE(P.Out.find("sweep: 2/2 points, "), std::string::npos) << P.Out;
    EXPECT_NE(P.Out.find(" points/s, ETA "), std::string::npos) << P.Out;
}

TEST(Sweep, ShardsMergeIntoTheUnshardedFileByteForByte)
{
    const std::string All = Dir() + "/all_jobs2.csv";
    ASSERT_EQ(Tool("sweep " + Grid + " --jobs 2 --csv " + All).Status, 0);
    const std::string Unsharded = Slurp(All);
    ASSERT_GT(Unsharded.size(), 1000u);
    for (int N : {1, 3, 7})
    {
        std::string Files;
        for (int I = 0; I < N; ++I)
        {
            const std::string F = Dir() + "/shard_" + std::to_string(I) + "_of_" + std::to_string(N) + ".csv";
            const FRun R = Tool("sweep " + Grid + " --shard " + std::to_string(I) + "/" + std::to_string(N) + " --csv " + F);
            ASSERT_EQ(R.Status, 0) << R.Out;
            Files = " " + F + Files; // in reverse order: the merge orders them by their shard lines
        }
        const std::string Merged = Dir() + "/merged_" + std::to_string(N) + ".csv";
        const FRun M = Tool("sweep-merge --csv " + Merged + Files);
        ASSERT_EQ(M.Status, 0) << M.Out;
        EXPECT_EQ(Slurp(Merged), Unsharded) << "N = " << N;
    }
    // A missing shard, a shard of another sweep, and a shard given twice are refused.
    const std::string S0 = Dir() + "/shard_0_of_3.csv", S1 = Dir() + "/shard_1_of_3.csv";
    EXPECT_EQ(Tool("sweep-merge --csv " + Dir() + "/bad.csv " + S0 + " " + S1).Status, 2);
    EXPECT_EQ(Tool("sweep-merge --csv " + Dir() + "/bad.csv " + S0 + " " + S1 + " " + S1).Status, 2);
    ASSERT_EQ(Tool("sweep --slips 0.1,0.2,0.3 --shard 2/3 --quiet --csv " + Dir() + "/other.csv").Status, 0);
    EXPECT_EQ(Tool("sweep-merge --csv " + Dir() + "/bad.csv " + S0 + " " + S1 + " " + Dir() + "/other.csv").Status, 2);
    EXPECT_EQ(Tool("sweep-merge --csv " + Dir() + "/bad.csv " + All).Status, 2); // not a shard
}

TEST(Sweep, RowsEqualTheDrawbarCsvBitForBit)
{
    // One computation: the point columns of a sweep row are the drawbar CSV's for the same condition.
    const std::string D = Dir() + "/d.csv", S = Dir() + "/s.csv";
    ASSERT_EQ(Tool("drawbar --class clay --condition wet --inflation-kpa 60,120 --slips 0.1,0.25 --no-plot --csv " + D).Status, 0);
    ASSERT_EQ(Tool("sweep --class clay --condition wet --front-inflation-kpa 60 --rear-inflation-kpa 120 --slips 0.1,0.25 --quiet --csv " + S).Status, 0);
    std::vector<std::string> DL = Lines(Slurp(D));
    const std::vector<std::string> SL = Lines(Slurp(S));
    ASSERT_EQ(DL.size(), 6u); // the three '#' lines (version, commit, command), the header, two rows
    ASSERT_EQ(DL[0].rfind("# version: ", 0), 0u);
    DL.erase(DL.begin(), DL.begin() + 3);
    ASSERT_EQ(SL.size(), 7u);
    const std::string PointHeader = Tools::DrawbarPointHeader();
    ASSERT_EQ(DL[0].rfind(PointHeader, 0), 0u);
    const size_t At = SL[4].find(PointHeader);
    ASSERT_NE(At, std::string::npos);
    const size_t Columns = Fields(PointHeader).size();
    for (size_t I = 0; I < 2; ++I)
    {
        const std::vector<std::string> DF = Fields(DL[1 + I]), SF = Fields(SL[5 + I]);
        const size_t Offset = Fields(SL[4]).size() - Columns;
        for (size_t K = 0; K < Columns; ++K)
            EXPECT_EQ(DF[K], SF[Offset + K]) << Fields(PointHeader)[K];
    }
}

TEST(Sweep, BadInputNamesTheOption)
{
    const FRun Class = Tool("sweep --class loam,peat --csv /dev/null");
    EXPECT_EQ(Class.Status, 2);
    EXPECT_NE(Class.Out.find("unknown soil class 'peat'"), std::string::npos) << Class.Out;
    const FRun Range = Tool("sweep --slips 0.3:0.1:0.05 --csv /dev/null");
    EXPECT_EQ(Range.Status, 2);
    EXPECT_NE(Range.Out.find("--slips"), std::string::npos) << Range.Out;
    const FRun Shard = Tool("sweep --shard 3/3 --csv /dev/null");
    EXPECT_EQ(Shard.Status, 2);
    EXPECT_NE(Shard.Out.find("--shard = 3/3"), std::string::npos) << Shard.Out;
    const FRun Inflation = Tool("sweep --inflation-kpa 10 --csv /dev/null");
    EXPECT_EQ(Inflation.Status, 2);
    EXPECT_NE(Inflation.Out.find("20 .. 400"), std::string::npos) << Inflation.Out;
    EXPECT_EQ(Tool("sweep --mode set-pull --slips 0.1 --csv /dev/null").Status, 2);
    EXPECT_EQ(Tool("sweep --surface asphalt --theta 0.2 --csv /dev/null").Status, 2);
    EXPECT_EQ(Tool("-VehicleSoilClass=clay sweep --class loam --csv /dev/null").Status, 2);
    // A CSV onto /dev/null is written into it, never renamed over it (that replaced the device; issue 18, item 4).
    ASSERT_EQ(Tool("sweep --slips 0.1 --quiet --csv /dev/null").Status, 0);
    struct stat Null{};
    ASSERT_EQ(::stat("/dev/null", &Null), 0);
    EXPECT_TRUE(S_ISCHR(Null.st_mode)) << "/dev/null is no longer a device";
}

TEST(Sweep, JsonSpecFileGivesTheSameRowsAsTheOptions)
{
    const std::string Spec = Dir() + "/spec.json";
    std::ofstream(Spec) << R"({"class": ["loam", "clay"], "condition": "firm,wet", "inflation_kpa": [80, 160],
                              "slips": [0.1, 0.2]})";
    const std::string A = Dir() + "/spec.csv", B = Dir() + "/opts.csv";
    ASSERT_EQ(Tool("sweep --spec " + Spec + " --quiet --csv " + A).Status, 0);
    ASSERT_EQ(Tool("sweep " + Grid + " --csv " + B).Status, 0);
    std::vector<std::string> LA = Lines(Slurp(A)), LB = Lines(Slurp(B));
    ASSERT_EQ(LA.size(), LB.size());
    for (size_t I = 3; I < LA.size(); ++I) // all but the version, commit and command lines
        EXPECT_EQ(LA[I], LB[I]) << I;
    std::ofstream(Dir() + "/bad_spec.json") << R"({"clas": ["loam"]})";
    const FRun Bad = Tool("sweep --spec " + Dir() + "/bad_spec.json --csv /dev/null");
    EXPECT_EQ(Bad.Status, 2);
    EXPECT_NE(Bad.Out.find("unknown option 'clas'"), std::string::npos) << Bad.Out;
}

TEST(Sweep, GnuParallelRunsTheShardsAndTheyMerge)
{
    // Docs/Sweeps.md: `parallel` (Debian package parallel, in build.sh's list) runs one shard per job; the merge is
    // the unsharded file.
    ASSERT_EQ(Acres::Tests::RunProcess({"parallel", "--will-cite", "--version"}).Status, 0)
        << "GNU parallel is missing: apt-get install parallel";
    const std::string D = Dir() + "/parallel";
    std::filesystem::remove_all(D);
    std::filesystem::create_directories(D);
    const std::string Bin = TERRAMECHANICS_BIN;
    // Real processes (parallel starts the tool): their exit statuses and files.
    const FRun P = Acres::Tests::RunProcess(Acres::Tests::Words("parallel --will-cite --halt now,fail=1 -j 2 " + Bin +
                                                                " sweep " + Grid + " --shard {}/4 --csv " + D +
                                                                "/shard_{}.csv ::: 0 1 2 3"));
    ASSERT_EQ(P.Status, 0) << P.Out;
    const FRun M = Tool("sweep-merge --csv " + D + "/merged.csv " + D + "/shard_0.csv " + D + "/shard_1.csv " + D +
                        "/shard_2.csv " + D + "/shard_3.csv");
    ASSERT_EQ(M.Status, 0) << M.Out;
    ASSERT_EQ(Tool("sweep " + Grid + " --csv " + D + "/all.csv").Status, 0);
    EXPECT_EQ(Slurp(D + "/merged.csv"), Slurp(D + "/all.csv"));
}

TEST(Sweep, SlurmArrayScriptParsesAndItsShardsCoverEveryPoint)
{
    // No Slurm daemon runs here (Docs/Sweeps.md says why); the script is checked with bash -n, and its dry run
    // prints the command of every array task: shard I/N for I = 0 .. N-1, each once, then the merge.
    const std::string Script = Tests::RepoPath("Calibration/Sweeps/sweep_array.sbatch");
    ASSERT_TRUE(std::filesystem::exists(Script)) << Script;
    EXPECT_EQ(Acres::Tests::RunProcess({"bash", "-n", Script}).Status, 0);
    const FRun Dry = Acres::Tests::RunProcess({"bash", Script}, "", Acres::Tests::EStderr::Merge, "",
                                              {"SWEEP_DRY_RUN=1", "SWEEP_SHARDS=7"});
    ASSERT_EQ(Dry.Status, 0) << Dry.Out;
    for (int I = 0; I < 7; ++I)
        EXPECT_NE(Dry.Out.find("--shard " + std::to_string(I) + "/7 "), std::string::npos) << I << "\n" << Dry.Out;
    EXPECT_EQ(Dry.Out.find("--shard 7/7"), std::string::npos);
    EXPECT_NE(Dry.Out.find("#SBATCH --array=0-6"), std::string::npos) << Dry.Out;
    EXPECT_NE(Dry.Out.find("--dependency=afterok:"), std::string::npos) << Dry.Out;
    EXPECT_NE(Dry.Out.find("sweep-merge --csv"), std::string::npos) << Dry.Out;
}
