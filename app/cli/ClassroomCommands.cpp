#include "app/cli/ClassroomCommands.h"

#include "app/cli/CliCommands.h"
#include "app/cli/CliSupport.h"
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"

#include <iostream>
#include <sstream>

namespace qnav::cli {

namespace {
/// `text` wrapped at `width` columns, each line indented by `indent` spaces.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t width = 96) {
    std::string out, line;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
        if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
            out += std::string(indent, ' ') + line + '\n';
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty())
        out += std::string(indent, ' ') + line + '\n';
    return out;
}
}  // namespace

ClassroomCommands::ClassroomCommands(CLI::App& app) {
    ReproduceOptions& r = reproduceOptions_;
    reproduce_ = app.add_subcommand(
        "reproduce",
        "The paper's experiment: one run drawn as Figs. 8 to 11 (.png, .svg, .csv) with report.md "
        "setting it beside the paper's claims");
    reproduce_->add_option(
        "--maze", r.maze,
        "Maze file (default: the scenario's maze for --preset SCENARIO, else the "
        "bundled mazes/spiral.json)");
    addParamOptions(reproduce_, r.layers, "Preset or scenario (default: paper)");
    reproduce_->add_option("--seed", r.seed,
                           "Seed of the run (default: the median run of --context-seeds, a typical "
                           "run rather than a lucky one)");
    reproduce_->add_option("--context-seeds", r.contextSeeds,
                           "Seeds A..B run too, to place this run among them, or \"none\" "
                           "(default 1..100)");
    reproduce_->add_option("--settle-window", r.settleWindowSteps,
                           "Steps of the window in which Q-values must stay put (default 50)");
    reproduce_->add_option("--settle-threshold", r.settleThresholdQ,
                           "Largest change of a Q-value in that window that counts as settled "
                           "(default 0.5)");
    reproduce_->add_option("--threads", r.threads, "Worker threads for the context seeds");
    reproduce_->add_option("--out", r.out, "Output directory (default: paper-figures)");

    CompareOptions& c = compareOptions_;
    compare_ = app.add_subcommand("compare",
                                  "Parameter sets over the same seeds: comparison.csv, "
                                  "comparison.md and comparison.png/.svg");
    compare_->add_option("--maze", c.maze, "Maze file (qnav-maze JSON)")->required();
    compare_->add_option("--presets", c.presets, "Presets or scenarios, comma-separated: A,B,...")
        ->required()
        ->delimiter(',');
    compare_->add_option("--seeds", c.seeds, "Seeds A..B (inclusive), the same for every set")
        ->required();
    addParamOptions(compare_, c.layers, nullptr);  // the sets' presets are --presets
    compare_->add_option("--threads", c.threads, "Worker threads (default: all cores)");
    compare_->add_option("--out", c.out, "Output directory (created if missing)")->required();

    scenarios_ = app.add_subcommand(
        "scenarios",
        "Lists the classroom scenarios (use one with --preset NAME, or the GUI's Scenarios menu)");
    scenarios_->add_flag("--markdown", scenariosMarkdown_, "As a Markdown list");
}

std::optional<int> ClassroomCommands::runParsed() {
    // Errors reach runCli's handler, which reports every sub-command's the same way.
    if (reproduce_->parsed())
        return runReproduceCommand(reproduceOptions_);
    if (compare_->parsed())
        return runCompareCommand(compareOptions_);
    if (scenarios_->parsed())
        return runScenarios();
    return std::nullopt;
}

int ClassroomCommands::runScenarios() const {
    for (const auto& s : scenarios()) {
        std::string sets = "--preset " + s.preset;
        for (const auto& [key, value] : s.settings)
            sets += " --set " + key + "=" + value;
        std::string edits;
        for (const auto& edit : s.rewardEdits)
            edits += (edits.empty() ? "" : ", ") + rewardEditText(edit);
        if (scenariosMarkdown_) {
            std::cout << "- **" << s.name << "**: " << s.title << " (maze `mazes/" << s.mazeFile
                      << "`, " << sets << (edits.empty() ? "" : "; rewards: " + edits) << "). "
                      << s.description << "\n";
            continue;
        }
        std::cout << s.name << ": " << s.title << "\n    maze: mazes/" << s.mazeFile
                  << "\n    parameters: " << sets << '\n';
        if (!edits.empty())
            std::cout << "    rewards: " << edits << '\n';
        std::cout << "    try: qnav-cli reproduce --preset " << s.name << " --out " << s.name
                  << '\n';
        std::cout << wrapped(s.description, 4);
    }
    return kExitSuccess;
}

}  // namespace qnav::cli
