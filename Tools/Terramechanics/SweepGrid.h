// SweepGrid.h: the grid of a calibration sweep (issue 16) and its run, shared by `terramechanics sweep` and the
// Python module `acres`. The grid is the product of lists, given as the sweep's options (option name -> text, as
// typed: "loam,clay", "0.05:0.30:0.05"), from the command line, a JSON spec file or Python keywords alike. Point p
// of the grid is condition p / S at input p % S (S slips or pulls); every point runs RunDrawbarPoint (DrawbarRun.h).
// A shard I/N holds the points p with p % N == I, so the shards of N processes merge into the unsharded file.
#pragma once

#include "DrawbarRun.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace Acres::Tools
{
/// The option names a grid takes (without the leading dashes), in the order of the CSV's input columns.
const std::vector<std::string>& SweepOptionNames();

struct FSweepGrid
{
    std::vector<std::string> Vehicles, Configs, Surfaces, Classes, Conditions;
    std::vector<std::optional<double>> Thetas, Densities, Wetness;
    std::vector<std::pair<std::optional<double>, std::optional<double>>> Inflations; ///< [kPa] front, rear
    std::vector<double> Ballasts, Speeds, Slopes;
    std::vector<double> Inputs;             ///< slips (set-slip) or pulls / weight (set-pull)
    EDrawbarMode Mode = EDrawbarMode::SetSlip;
    int Gear = -1;
    double DtS = 1.0 / 120.0;
    /// The grounds: the classes x conditions x thetas x densities, then the surfaces.
    struct FGround
    {
        std::string Surface, ClassId, Condition;
        std::optional<double> Theta, DensityMgM3;
    };
    std::vector<FGround> Grounds;
    /// The configurations read once per vehicle and file (index: vehicle * Configs.size() + config).
    std::vector<std::shared_ptr<const FVehicleConfig>> Loaded;
    /// FNV-1a 64 of the resolved grid: the options as parsed and the contents of every file the configs were read
    /// from (a config edited between two shards changes it). A shard's header carries it; sweep-merge checks it.
    uint64_t Hash = 0;

    uint64_t ConditionCount() const;
    uint64_t PointCount() const { return ConditionCount() * Inputs.size(); }
    /// The drawbar request of condition C (the mixed-radix digits of C over the lists).
    FDrawbarRequest Condition(uint64_t C) const;
    const FVehicleConfig& LoadedFor(uint64_t C) const;
};

/// Builds and checks the grid: every list parsed, every condition resolved once (so a bad value stops the sweep
/// before it starts, with the option's name). Throws FDrawbarInputError (or FConfigError for a config file).
FSweepGrid BuildSweepGrid(const std::map<std::string, std::string>& Options);
/// The options of a JSON spec file: {"class": ["loam", "clay"], "slips": "0.05:0.30:0.05", "speed": 2, ...}.
std::map<std::string, std::string> SweepOptionsFromJson(const std::string& Text, const std::string& FileName);

/// The CSV header (inputs, then the outputs) and the row of point P with its result.
std::string SweepHeader();
std::string SweepRow(const FSweepGrid& Grid, uint64_t Point, const FResolvedDrawbar& Run,
                     const Bench::FDrawbarPoint& Result);

struct FSweepProgress
{
    uint64_t Done = 0, Total = 0;
    double ElapsedS = 0.0;
};

/// Runs the points of shard Shard/ShardCount on Jobs threads; Row(point, text) is called in point order (from the
/// calling thread); Progress about once a second and at the end.
void RunSweep(const FSweepGrid& Grid, uint64_t Shard, uint64_t ShardCount, int Jobs,
              const std::function<void(uint64_t, const std::string&)>& Row,
              const std::function<void(const FSweepProgress&)>& Progress = {});

/// The '#' lines that open a sweep CSV: the tool version, the git commit of the build, the command, the points.
std::string SweepMetadata(const std::string& Command, uint64_t Points);

/// FNV-1a 64 of Text, continuing from Seed (the offset basis by default).
uint64_t HashText(std::string_view Text, uint64_t Seed = 0xcbf29ce484222325ull);
/// The most points of one sweep (the grid's product of list sizes is counted with checked arithmetic).
inline constexpr uint64_t MaxSweepPoints = 100000000ull;
/// The most grounds (classes x conditions x thetas x densities) of one sweep: each is held in memory.
inline constexpr uint64_t MaxSweepGrounds = 1000000ull;

/// The '#' lines and the column header of a shard, as sweep-merge checks them.
struct FShardHeader
{
    uint64_t Shard = 0, Count = 0; ///< "# shard: I/N"
    uint64_t Points = 0;           ///< "# points: P", the points of the whole grid
    std::string Grid;              ///< "# grid: HASH" (HashText of the spec and FSweepGrid::Hash, in hex)
    std::string Meta;              ///< the '#' lines but the shard's own two, each with its newline
    std::string Header;            ///< the column header (without its newline)
};
/// Parses the lines of a shard up to and with its column header (Lines: each line with its newline). Throws
/// FDrawbarInputError naming Path and the line when a line is missing or malformed.
FShardHeader ParseShardHeader(const std::string& Lines, const std::string& Path);

/// Parses "I/N" (0 <= I < N).
std::pair<uint64_t, uint64_t> ParseShard(const std::string& Text);
} // namespace Acres::Tools
