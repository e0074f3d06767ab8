#pragma once
// The sub-commands that draw figures (they link the widgets library and run Qt offscreen):
// `reproduce` (the paper's Figs. 8 to 11 and report.md for one run) and `compare` (parameter sets
// over the same seeds), and the sweep's heat maps. Both commands throw BadInput for bad input.
// In a build with Qt they are ReproduceCommand.cpp, CompareCommand.cpp and SweepFigures.cpp;
// without it, FigureCommandsUnavailable.cpp says so for each; FigureCommands.cpp says which.

#include "core/config/ParamSources.h"
#include "core/experiments/SweepResults.h"

#include <optional>
#include <string>
#include <vector>

namespace qnav::cli {

/// Layers that start from the paper preset (reproduce's and compare's default).
inline ParamLayers paperPresetLayers() {
    ParamLayers layers;
    layers.preset = "paper";
    return layers;
}

struct ReproduceOptions {
    std::string maze;  ///< empty: the bundled spiral
    /// --steps, --episodes, --preset (default paper), --config, --set.
    ParamLayers layers = paperPresetLayers();
    std::optional<std::string> seed;      ///< empty: the median run of the context seeds
    std::string contextSeeds = "1..100";  ///< "none" for no context
    int settleWindowSteps = 50;
    double settleThresholdQ = 0.5;
    unsigned threads = 0;
    std::string out = "paper-figures";
};

struct CompareOptions {
    std::string maze;
    std::vector<std::string> presets;  ///< each set's preset, under `layers`
    std::string seeds;
    ParamLayers layers;  ///< --steps, --episodes, --config, --set over every set
    unsigned threads = 0;
    std::string out;
};

/// Writes the sweep's heat maps (escape rate, median steps; PNG and SVG) into `dir`. False and
/// `error` on failure.
bool writeSweepHeatMaps(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells,
                        const std::string& dir, std::string* error);
/// The heat maps' file names, for the CLI's message.
std::string sweepHeatMapFileNames();

/// True when this qnav-cli was built with the figure commands (Qt available).
bool figureCommandsAvailable();
int runReproduceCommand(const ReproduceOptions& options);
int runCompareCommand(const CompareOptions& options);

}  // namespace qnav::cli
