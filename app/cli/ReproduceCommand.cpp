// qnav-cli reproduce: one run of the paper's experiment drawn as its Figs. 8 to 11, with the CSV
// behind each figure and report.md setting the run beside the paper's claims.
#include "app/cli/CliSupport.h"
#include "app/cli/FigureCommands.h"
#include "app/cli/HeadlessQt.h"
#include "core/config/ParamRegistry.h"
#include "core/config/Scenarios.h"
#include "core/experiments/Batch.h"
#include "core/experiments/PaperFigureCsv.h"
#include "core/experiments/PaperReportMarkdown.h"
#include "widgets/figures/ReproduceFigures.h"

#include <QString>

#include <iostream>

namespace qnav::cli {

namespace {

/// The command that makes the same files again, with the seed spelled out.
std::string rerunCommand(const ReproduceOptions& o, std::uint64_t seed) {
    std::string command = "qnav-cli reproduce";
    if (!o.maze.empty())
        command += " --maze " + o.maze;
    const ParamLayers& layers = o.layers;
    command += " --preset " + layers.preset + " --seed " + std::to_string(seed);
    if (layers.maxSteps)
        command += " --steps " + std::to_string(*layers.maxSteps);
    if (layers.episodes)
        command += " --episodes " + std::to_string(*layers.episodes);
    if (!layers.configFile.empty())
        command += " --config " + layers.configFile.string();
    for (const auto& setting : layers.settings)
        command += " --set " + setting;
    return "`" + command + "`";
}

}  // namespace

int runReproduceCommand(const ReproduceOptions& o) {
    // No --maze: the scenario's maze when --preset names a scenario, else the paper's spiral.
    const Scenario* scenario = findScenario(o.layers.preset);
    const std::string bundled = scenario ? scenario->mazeFile : std::string("spiral.json");
    const std::string mazeFile = o.maze.empty() ? bundledMazeFile(bundled).string() : o.maze;
    const Maze maze = loadMazeOrThrow(mazeFile);
    SimulationParams params = resolveParams(o.layers);
    if (o.settleWindowSteps < 1)
        throw BadInput("--settle-window: expected at least 1 step");
    if (!(o.settleThresholdQ > 0.0))
        throw BadInput("--settle-threshold: expected a positive number");
    if (!isTabular(params.learner))
        throw BadInput("learner: the paper's Figs. 10 and 11 follow a Q-table of states; " +
                       std::string(learnerName(params.learner)) +
                       " has none (use run or compare for it)");

    PaperFigureOptions figures;
    PaperReportOptions& report = figures.report;
    report.settle = {o.settleWindowSteps, o.settleThresholdQ};
    report.mazeFile = o.maze.empty() ? "mazes/" + bundled : o.maze;

    std::optional<BatchResult> context;
    std::string contextRange;
    if (o.contextSeeds != "none") {
        const auto [first, last] = parseSeedRange(o.contextSeeds, "--context-seeds");
        context = runBatch(maze, params, first, last, o.threads);
        contextRange = std::to_string(first) + ".." + std::to_string(last);
    }
    if (o.seed) {
        params = valueOrThrow(setParameter(params, "seed", *o.seed), "--seed");
        report.seedNote = "given with --seed";
    } else if (context) {
        params.seed = medianRunSeed(*context);
        report.seedNote = "the run of seeds " + contextRange +
                          " whose steps to exit are closest to their median, the smallest such "
                          "seed on ties: a typical run, not a lucky one";
    } else {
        params.seed = 1;
        report.seedNote = "the default seed";
    }
    const auto dir = prepareOutputDir(o.out);

    Simulation simulation(maze, params);
    simulation.runAll();
    const auto& history = simulation.history();
    if (context)
        report.context = paperRunContext(
            *context, history.episodes().empty() ? 0 : history.episodes()[0].stepCount);
    report.madeBy = rerunCommand(o, params.seed);

    HeadlessQt qt;
    QString error;
    QStringList written;
    if (!writePaperFigures(simulation, QString::fromStdString(dir.string()), figures, &error,
                           &written))
        throw std::runtime_error(error.toStdString());

    const PaperFindings findings = analysePaperRun(simulation, report);
    std::cout << "qnav-cli reproduce: seed " << params.seed << ", "
              << (findings.escape.firstEscapeStepInEpisode
                      ? "got out after " +
                            std::to_string(*findings.escape.firstEscapeStepInEpisode) + " steps"
                      : "did not get out in " + std::to_string(findings.steps) + " steps")
              << "; backward moves " << findings.backward.before << " in steps 1 to "
              << report.backwardSplitStep << ", " << findings.backward.after << " after; Q-values "
              << (findings.qSettleStep
                      ? "settle after step " + std::to_string(*findings.qSettleStep)
                      : std::string("do not settle"))
              << ", greedy policy after step " << findings.greedySettleStep << "; wrote "
              << (dir / kPaperReportName).string() << " and " << written.size() - 1
              << " more files\n";
    return 0;
}

}  // namespace qnav::cli
