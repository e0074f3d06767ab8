#include "app/cli/CliCommands.h"

#include "app/cli/ClassroomCommands.h"
#include "app/cli/CliSupport.h"
#include "app/cli/ProgressBar.h"
#include "app/cli/SweepCommands.h"
#include "core/common/AtomicFileSet.h"
#include "core/common/NumberFormat.h"
#include "core/config/ParamRegistry.h"
#include "core/config/ParamSources.h"
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"
#include "core/experiments/Batch.h"
#include "core/formats/ExperimentFile.h"
#include "core/formats/QTableFiles.h"
#include "core/formats/RunSummary.h"
#include "core/formats/StepsCsv.h"
#include "core/maze/MazeGenerators.h"
#include "core/maze/MazeImporters.h"
#include "core/maze/MazeJson.h"
#include "core/maze/MazeValidator.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace qnav::cli {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
    std::string maze;
    /// --steps, --episodes, --preset, --config, --set and --seed (run). The seed is kept as text
    /// and read by the parameter registry: CLI11 would read "-3" into an unsigned seed as
    /// 2^64 - 3 instead of refusing it.
    ParamLayers layers;
    std::string out;
    std::string seeds;
    unsigned threads = 0;
    std::string saveExperiment;  ///< run: also the experiment file of the run, or empty
    bool noStepsCsv = false;     ///< run: leave steps.csv out
};

void addSimulationOptions(CLI::App* command, RunOptions& o) {
    command->add_option("--maze", o.maze, "Maze file (qnav-maze JSON)")->required();
    addParamOptions(command, o.layers);
    command->add_option("--out", o.out, "Output directory (created if missing)")->required();
}

/// Stages qtable.csv and summary.json of a finished run, prints the run's one-line summary,
/// and commits the files: what `run` and `replay` both write.
void finishRunOutputs(AtomicFileSet& files, const fs::path& dir, const Simulation& simulation,
                      const std::string& mazeFile, const char* command, bool wroteStepsCsv) {
    // Linear Q has weights over features, not a table of states: weights.csv in its place;
    // DQN's network has neither (summary.json counts its parameters).
    const LearnerKind learner = simulation.agent().learner();
    std::vector<std::string> written;
    if (wroteStepsCsv)
        written.push_back((dir / "steps.csv").string());
    if (isTabular(learner)) {
        files.stage(dir / "qtable.csv", qTableCsv(simulation.qTable(), simulation.encoder()));
        written.push_back("qtable.csv");
    } else if (learnsLinearWeights(learner)) {
        files.stage(dir / "weights.csv",
                    linearWeightsCsv(simulation.qTable(), simulation.agent().linearFeatures()));
        written.push_back("weights.csv");
    }
    written.push_back("summary.json");
    if (!wroteStepsCsv)
        written.front() = (dir / written.front()).string();
    files.stage(dir / "summary.json", runSummaryJson(simulation, mazeFile).dump(2) + "\n");
    files.commit();
    const auto outcomes = episodeOutcomes(simulation.history());
    int escaped = 0;
    for (const auto& e : outcomes)
        escaped += e.escaped ? 1 : 0;
    std::cout << "qnav-cli " << command << ": " << outcomes.size() << " episode(s), " << escaped
              << " escaped";
    if (!outcomes.empty())
        std::cout << "; episode 1: " << (outcomes[0].escaped ? "escaped" : "did not escape")
                  << " in " << outcomes[0].steps << " steps";
    std::cout << "; wrote ";
    for (std::size_t i = 0; i < written.size(); ++i)
        std::cout << (i ? ", " : "") << written[i];
    std::cout << "\n";
}

int commandRun(const RunOptions& o) {
    const Maze maze = loadMazeOrThrow(o.maze);
    const SimulationParams params = resolveParams(o.layers);
    const fs::path dir = prepareOutputDir(o.out);
    Simulation simulation(maze, params);
    AtomicFileSet files;
    // The run happens as steps.csv is written, so its memory stays flat however long it is.
    if (o.noStepsCsv)
        runReleasingSteps(simulation);
    else
        files.stage(dir / "steps.csv",
                    [&simulation](std::ostream& out) { runWritingStepsCsv(simulation, out); });
    if (!o.saveExperiment.empty())
        files.stage(o.saveExperiment, experimentToJson(experimentOf(simulation, o.maze)));
    finishRunOutputs(files, dir, simulation, o.maze, "run", !o.noStepsCsv);
    if (!o.saveExperiment.empty())
        std::cout << "qnav-cli run: saved the experiment " << o.saveExperiment << "\n";
    return kExitSuccess;
}

struct ReplayOptions {
    std::string experiment;
    std::string out;
    bool noStepsCsv = false;
};

/// Re-creates the run of an experiment file from its first checkpoint, step by step on one
/// thread, writing steps.csv as it goes (so that memory stays flat), and checks that it ends
/// where the file says it was saved.
int commandReplay(const ReplayOptions& o) {
    const auto loaded = loadExperimentFile(o.experiment);
    if (!loaded.ok())
        throw BadInput(o.experiment + ": " + loaded.errorText());
    const Experiment& experiment = *loaded;
    if (!experiment.run)
        throw BadInput(o.experiment +
                       ": holds no run (a version 1 experiment: a maze, parameters and a "
                       "Q-table); nothing to replay");
    const SavedRun& saved = *experiment.run;
    const fs::path dir = prepareOutputDir(o.out);
    std::unique_ptr<Simulation> simulation;
    try {
        simulation = Simulation::restore(experiment.maze, saved.journal, 0);
    } catch (const std::invalid_argument& e) {
        throw BadInput(o.experiment + ": /run/checkpoints/0: " + e.what());
    }
    ProgressBar progress("replay");
    const auto replayWhile = [&](const std::function<void()>& afterSlice) {
        while (simulation->stepIndex() < saved.steps) {
            const std::size_t until =
                std::min(saved.steps, simulation->stepIndex() + kStreamedStepsAtOnce);
            if (!simulation->replayInputs(saved.journal, until))
                break;
            afterSlice();
            progress.update(simulation->stepIndex(), saved.steps);
        }
        simulation->replayInputs(saved.journal, saved.steps);  // the inputs at the last step
    };
    AtomicFileSet files;
    if (o.noStepsCsv) {
        replayWhile([&] { simulation->releaseStepsBefore(simulation->history().size()); });
    } else {
        files.stage(dir / "steps.csv", [&](std::ostream& out) {
            StepsCsvWriter csv(out, simulation->history(), simulation->encoder());
            replayWhile([&] {
                csv.writeNewSteps();
                simulation->releaseStepsBefore(csv.stepsWritten());
            });
            csv.writeNewSteps();
        });
    }
    progress.finish();
    if (simulation->stepIndex() != saved.steps || simulation->qTable().values() != saved.qTable ||
        simulation->tau() != saved.tau)
        throw BadInput(o.experiment + ": /run: the saved run does not replay to step " +
                       std::to_string(saved.steps) +
                       " with the Q-table and temperature saved; was it saved by another version "
                       "of QNav?");
    finishRunOutputs(files, dir, *simulation,
                     experiment.mazeFile.empty() ? o.experiment : experiment.mazeFile, "replay",
                     !o.noStepsCsv);
    return kExitSuccess;
}

int commandBatch(const RunOptions& o) {
    const Maze maze = loadMazeOrThrow(o.maze);
    const SimulationParams params = resolveParams(o.layers);
    const auto [first, last] = parseSeedRange(o.seeds, "--seeds");
    const fs::path dir = prepareOutputDir(o.out);
    ProgressBar progress("batch");
    const BatchResult result =
        runBatch(maze, params, first, last, o.threads,
                 [&](std::size_t done, std::size_t total) { progress.update(done, total); });
    progress.finish();
    AtomicFileSet files;
    files.stage(dir / "runs.csv", batchRunsCsv(result));
    const auto summary = batchSummaryJson(result, maze, params, o.maze);
    files.stage(dir / "summary.json", summary.dump(2) + "\n");
    files.commit();
    std::cout << "qnav-cli batch: " << result.runs.size() << " runs, escape_rate "
              << summary["escape_rate"].get<double>() << ", median_steps_to_exit "
              << summary["median_steps_to_exit"].get<double>() << "; wrote "
              << (dir / "runs.csv").string() << ", summary.json\n";
    return kExitSuccess;
}

int commandValidate(const std::vector<std::string>& files) {
    int failed = 0;
    for (const auto& file : files) {
        const auto result = loadMazeFile(file);
        const std::string warnings =
            formatIssueLines(file, result.issues, Issue::Severity::Warning);
        if (!warnings.empty())
            std::cerr << warnings << '\n';
        if (result.ok()) {
            const Maze& m = *result.value;
            std::cout << file << ": ok (" << m.walls.size() << " walls, " << m.boxes.size()
                      << " boxes, " << m.cones.size() << " cones)\n";
        } else {
            ++failed;
            std::istringstream lines(formatIssueLines(file, result.issues, Issue::Severity::Error));
            for (std::string line; std::getline(lines, line);)
                std::cerr << "qnav-cli: error: " << line << '\n';
        }
    }
    return failed ? kExitBadInput : kExitSuccess;
}

struct GenerateOptions {
    std::string kind = "spiral";
    int segments = 8;
    double widthMm = 1100;
    bool clockwise = false;
    double rotateDeg = 0;
    std::string style = "walls";
    std::uint64_t seed = 1;
    std::string name;
    std::string description;
    std::string out;
};

int commandGenerate(const GenerateOptions& g) {
    // The spiral's corridor widths bound the corridor's too: outside them the corridor comes out
    // inside out (a negative width closes it in front of the start) or with its start in the
    // exit (a kilometre), or is refused without naming the option (zero).
    const auto checkWidth = [&g] {
        if (!(g.widthMm >= kSpiralNarrowestCorridorMm && g.widthMm <= kSpiralWidestCorridorMm))
            throw BadInput("--width-mm: expected " + formatNumber(kSpiralNarrowestCorridorMm) +
                           ".." + formatNumber(kSpiralWidestCorridorMm));
    };
    Maze maze;
    if (g.kind == "spiral") {
        SpiralSpec spec;
        spec.segments = g.segments;
        spec.corridorWidthM = g.widthMm / 1000.0;
        spec.clockwise = g.clockwise;
        spec.rotationDeg = g.rotateDeg;
        if (g.style == "walls")
            spec.style = SpiralSpec::Style::Walls;
        else if (g.style == "cones")
            spec.style = SpiralSpec::Style::ConesAndBoxes;
        else
            throw BadInput("--style: expected walls or cones, got \"" + g.style + "\"");
        if (g.segments < kSpiralFewestSegments || g.segments > kSpiralMostSegments)
            throw BadInput("--segments: expected " + std::to_string(kSpiralFewestSegments) + ".." +
                           std::to_string(kSpiralMostSegments));
        checkWidth();
        maze = makeSpiral(spec);
    } else if (g.kind == "room") {
        maze = makeOpenRoom({6.0, 5.0}, 1.0, g.seed);
    } else if (g.kind == "corridor") {
        // A corridor with four right-angle turns, alternating left and right.
        checkWidth();
        maze = makeCorridor({{0, 0}, {3.5, 0}, {3.5, 3}, {7, 3}, {7, 6}, {3.5, 6}},
                            g.widthMm / 1000.0, "Corridor with turns");
    } else {
        throw BadInput("generate: unknown kind \"" + g.kind + "\" (spiral, corridor or room)");
    }
    if (!g.name.empty())
        maze.name = g.name;
    if (!g.description.empty())
        maze.extraKeys["description"] = g.description;
    if (hasErrors(validateMaze(maze)))
        throw BadInput("generate: the generated maze is not valid");
    saveMazeFile(maze, g.out);
    std::cout << "qnav-cli generate: wrote " << g.out << " (" << maze.name << ")\n";
    return kExitSuccess;
}

struct ConvertOptions {
    std::string in;
    std::string out;
    std::optional<double> cellMm;
    std::optional<double> scale;
    std::string format;  ///< empty: from the extension of `in`
};

int commandConvert(const ConvertOptions& c) {
    auto text = [](double value) {
        std::ostringstream out;
        out << value;
        return out.str();
    };
    MazeImportOptions options;
    options.format =
        c.format.empty() ? mazeFileFormatFromExtension(c.in) : mazeFileFormatFromName(c.format);
    if (!options.format && !c.format.empty())
        throw BadInput("--format: expected micromouse, maz, aria or json, got \"" + c.format +
                       "\"");
    if (!options.format)
        throw BadInput(c.in + ": cannot tell the format from the extension \"" +
                       fs::path(c.in).extension().string() +
                       "\" (.txt micromouse, .maz, .map ARIA, .json); name it with --format");
    const MazeFileFormat format = *options.format;
    const std::string formatName(mazeFileFormatName(format));
    if (c.cellMm) {
        if (format != MazeFileFormat::MicromouseText && format != MazeFileFormat::MazBinary)
            throw BadInput("--cell-mm: applies to micromouse and maz mazes, not to " + formatName);
        if (!(std::isfinite(*c.cellMm) && *c.cellMm > 0.0 && *c.cellMm <= kMaxImportCellMm))
            throw BadInput("--cell-mm: expected a cell size above 0 and at most " +
                           text(kMaxImportCellMm) + " mm, got " + text(*c.cellMm));
        options.cellMm = *c.cellMm;
    }
    if (c.scale) {
        if (format != MazeFileFormat::AriaMap)
            throw BadInput("--scale: applies to aria maps, not to " + formatName);
        if (!(std::isfinite(*c.scale) && *c.scale > 0.0 && *c.scale <= 1000.0))
            throw BadInput("--scale: expected a factor above 0 and at most 1000, got " +
                           text(*c.scale));
        options.scale = *c.scale;
    }
    // Only a QNav file may be re-saved in place; any other source would be lost.
    std::error_code error;
    if (format != MazeFileFormat::QnavJson && fs::exists(c.out, error) &&
        fs::equivalent(c.in, c.out, error))
        throw BadInput(c.out + ": is the input file; writing the maze there would destroy it");
    const Maze maze = mazeOrThrow(c.in, importMazeFile(c.in, options));
    saveMazeFile(maze, c.out);
    std::cout << "qnav-cli convert: wrote " << c.out << " (" << formatName << " maze \""
              << maze.name << "\", " << maze.walls.size() << " walls)\n";
    return kExitSuccess;
}

int commandParams(bool markdown) {
    if (markdown) {
        std::cout << "| key | default | unit | range | meaning |\n|---|---|---|---|---|\n";
        const SimulationParams defaults;
        for (const auto& spec : parameterSpecs())
            std::cout << "| `" << spec.key << "` | " << spec.get(defaults) << " | " << spec.unit
                      << " | " << spec.boundsText() << " | " << spec.description << " |\n";
        return kExitSuccess;
    }
    const SimulationParams defaults;
    for (const auto& spec : parameterSpecs())
        std::cout << spec.key << " = " << spec.get(defaults)
                  << (spec.unit.empty() ? "" : " " + spec.unit) << "  " << spec.boundsText()
                  << "\n    " << spec.description << "\n";
    return kExitSuccess;
}

int commandPresets() {
    for (const auto& preset : presets()) {
        std::cout << preset.name << ": " << preset.title << "\n    " << preset.description << "\n";
        if (!preset.settings.empty()) {
            std::cout << "    sets:";
            for (const auto& [key, value] : preset.settings)
                std::cout << ' ' << key << '=' << value;
            std::cout << '\n';
        }
    }
    return kExitSuccess;
}

}  // namespace

int runCli(int argc, char** argv) {
    CLI::App app{
        "qnav-cli: headless runs of QNav, the Q-learning AmigoBot of \"A Reinforcement "
        "Learning Based Robotic Navigation System\".\nExit status: 0 success, 2 bad input "
        "(usage, maze, parameter), 1 other failure."};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("qnav-cli ") + QNAV_VERSION);

    RunOptions runOptions;
    CLI::App* run = app.add_subcommand(
        "run", "One run: writes DIR/steps.csv, DIR/qtable.csv, DIR/summary.json");
    addSimulationOptions(run, runOptions);
    run->add_option("--seed", runOptions.layers.seed, "Seed of the run's random generator");
    run->add_option("--save-experiment", runOptions.saveExperiment,
                    "Also save the run as an experiment file (the GUI opens it; qnav-cli replay "
                    "re-creates it)");
    run->add_flag("--no-steps-csv", runOptions.noStepsCsv,
                  "Leave out steps.csv (runs of millions of steps)");

    ReplayOptions replayOptions;
    CLI::App* replay = app.add_subcommand(
        "replay", "Re-creates the run of an experiment file: writes what run wrote (same bytes)");
    replay
        ->add_option("experiment", replayOptions.experiment,
                     "Experiment file (saved by the GUI or by run --save-experiment)")
        ->required();
    replay->add_option("--out", replayOptions.out, "Output directory (created if missing)")
        ->required();
    replay->add_flag("--no-steps-csv", replayOptions.noStepsCsv, "Leave out steps.csv");

    RunOptions batchOptions;
    CLI::App* batch =
        app.add_subcommand("batch", "Many seeds: writes DIR/runs.csv and DIR/summary.json");
    addSimulationOptions(batch, batchOptions);
    batch->add_option("--seeds", batchOptions.seeds, "Seeds A..B (inclusive)")->required();
    batch->add_option("--threads", batchOptions.threads,
                      "Worker threads (default: all cores); results do not depend on it");

    std::vector<std::string> validateFiles;
    CLI::App* validate =
        app.add_subcommand("validate", "Checks maze files; exit 2 if any has an error");
    validate->add_option("files", validateFiles, "Maze files")->required();

    GenerateOptions generateOptions;
    CLI::App* generate =
        app.add_subcommand("generate", "Writes a generated maze (spiral, corridor or room)");
    generate->add_option("kind", generateOptions.kind, "spiral, corridor or room")->required();
    generate->add_option("out", generateOptions.out, "Output maze file")->required();
    generate->add_option("--segments", generateOptions.segments,
                         "Spiral wall segments (8 = two turns)");
    generate->add_option("--width-mm", generateOptions.widthMm,
                         "Corridor width (spiral and corridor), mm");
    generate->add_flag("--clockwise", generateOptions.clockwise, "Mirror the spiral");
    generate->add_option("--rotate-deg", generateOptions.rotateDeg,
                         "Rotate the spiral about the start");
    generate->add_option("--style", generateOptions.style,
                         "walls, or cones (Fig. 7: cones inside, boxes outside)");
    generate->add_option("--seed", generateOptions.seed, "Room obstacle placement seed");
    generate->add_option("--name", generateOptions.name, "Maze name");
    generate->add_option("--description", generateOptions.description, "Maze description");

    ConvertOptions convertOptions;
    CLI::App* convert = app.add_subcommand(
        "convert", "Imports a micromouse text (.txt), .maz or ARIA .map maze as a QNav maze file");
    convert->add_option("in", convertOptions.in, "Maze file to import")->required();
    convert->add_option("out", convertOptions.out, "QNav maze file to write")->required();
    convert->add_option("--cell-mm", convertOptions.cellMm,
                        "Side of one grid cell, mm (micromouse and maz; default 900)");
    convert->add_option("--scale", convertOptions.scale,
                        "Multiplies an ARIA map's millimetres (default 1)");
    convert->add_option("--format", convertOptions.format,
                        "micromouse, maz, aria or json (default: from IN's extension)");

    bool markdown = false;
    CLI::App* params = app.add_subcommand(
        "params", "Lists every parameter key with its default, unit and meaning");
    params->add_flag("--markdown", markdown, "As a Markdown table");
    CLI::App* presetList = app.add_subcommand("presets", "Lists the named parameter sets");
    ClassroomCommands classroom(app);  // reproduce, compare, scenarios
    SweepCommands sweeps(app);         // sweep, merge

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0)
            return app.exit(e);  // --help, --version
        std::cerr << "qnav-cli: error: " << e.what() << "\n(see qnav-cli --help)\n";
        return kExitBadInput;
    }
    try {
        if (run->parsed())
            return commandRun(runOptions);
        if (replay->parsed())
            return commandReplay(replayOptions);
        if (batch->parsed())
            return commandBatch(batchOptions);
        if (validate->parsed())
            return commandValidate(validateFiles);
        if (generate->parsed())
            return commandGenerate(generateOptions);
        if (convert->parsed())
            return commandConvert(convertOptions);
        if (params->parsed())
            return commandParams(markdown);
        if (presetList->parsed())
            return commandPresets();
        if (auto status = classroom.runParsed())
            return *status;
        if (auto status = sweeps.runParsed())
            return *status;
    } catch (const BadInput& e) {
        std::cerr << "qnav-cli: error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const DestinationRefused& e) {  // an output named that may not be written
        std::cerr << "qnav-cli: error: " << e.what() << '\n';
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "qnav-cli: error: " << e.what() << '\n';
        return kExitFailure;
    }
    return kExitFailure;
}

}  // namespace qnav::cli
