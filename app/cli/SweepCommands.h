#pragma once
// The sweep sub-commands of qnav-cli (app/cli/SweepCommands.cpp):
//   sweep  a grid of parameter values times seeds, journaled so that it resumes where it stopped,
//          optionally one shard of it (--shard K/N) for several machines
//   merge  the shards of one sweep into the same files as the sweep run whole

#include "core/config/ParamSources.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace qnav::cli {

struct SweepOptions {
    std::string maze;
    std::vector<std::string> grid;  ///< KEY=A:B:STEP or KEY=v1,v2,...
    std::string seeds;              ///< A..B; empty: 1..100
    ParamLayers layers;  ///< --steps, --episodes, --preset, --config, --set under the grid
    unsigned threads = 0;
    std::string out;
    std::string shard;      ///< "K/N", empty for the whole sweep
    std::string resume;     ///< a sweep's output folder to continue
    bool yes = false;       ///< run a sweep larger than kLargeSweepUnits
    bool progress = false;  ///< progress on stderr also when it is not a terminal
};

struct MergeOptions {
    std::string out;
    std::vector<std::string> shards;
};

class SweepCommands {
  public:
    /// Adds `sweep` and `merge` to `app`; the options are parsed into this object.
    explicit SweepCommands(CLI::App& app);
    /// After app.parse(): the exit status of the sub-command parsed, if it is one of these.
    /// Throws BadInput (exit status 2) and other errors for runCli to report.
    std::optional<int> runParsed();

  private:
    CLI::App* sweep_ = nullptr;
    CLI::App* merge_ = nullptr;
    SweepOptions sweepOptions_;
    MergeOptions mergeOptions_;
};

int runSweepCommand(const SweepOptions& options);
int runMergeCommand(const MergeOptions& options);

}  // namespace qnav::cli
