// qnav-cli compare: parameter sets (presets or scenarios) over the same seeds of one maze, as
// comparison.csv, comparison.md and one figure (PNG and SVG).
#include "app/cli/CliSupport.h"
#include "app/cli/FigureCommands.h"
#include "app/cli/HeadlessQt.h"
#include "app/cli/ProgressBar.h"
#include "core/common/AtomicFileSet.h"
#include "core/common/NumberFormat.h"
#include "core/config/Presets.h"
#include "core/config/Scenarios.h"
#include "core/experiments/Comparison.h"
#include "widgets/figures/ComparisonFigure.h"

#include <QString>

#include <chrono>
#include <iostream>
#include <set>

namespace qnav::cli {

int runCompareCommand(const CompareOptions& o) {
    const Maze maze = loadMazeOrThrow(o.maze);
    const auto [first, last] = parseSeedRange(o.seeds, "--seeds");
    if (o.presets.empty())
        throw BadInput("--presets: name at least one preset");
    std::vector<ComparedSet> sets;
    std::set<std::string> seen;
    for (const auto& name : o.presets) {
        if (!seen.insert(name).second)
            throw BadInput("--presets: " + name + " is named twice");
        ComparedSet set;
        set.name = name;
        ParamLayers layers = o.layers;
        layers.preset = name;
        set.params = resolveParams(layers);
        if (const Preset* preset = findPreset(name))
            set.title = preset->title;
        else if (const Scenario* scenario = findScenario(name))
            set.title = scenario->title;
        sets.push_back(std::move(set));
    }
    const auto dir = prepareOutputDir(o.out);

    ProgressBar progress("compare");
    const auto start = std::chrono::steady_clock::now();
    const Comparison comparison =
        runComparison(maze, o.maze, sets, first, last, o.threads,
                      [&](std::size_t done, std::size_t total) { progress.update(done, total); });
    progress.finish();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    AtomicFileSet files;
    files.stage(dir / "comparison.csv", comparisonCsv(comparison));
    files.stage(dir / "comparison.md", comparisonMarkdown(comparison));
    if (comparison.episodes > 1)
        files.stage(dir / "learning_curve.csv", learningCurveCsv(comparison));
    files.commit();

    HeadlessQt qt;
    for (const char* name : {"comparison.png", "comparison.svg"}) {
        QString error;
        if (!saveComparisonFigure(comparison, QString::fromStdString((dir / name).string()),
                                  &error))
            throw std::runtime_error(error.toStdString());
    }

    std::cout << "qnav-cli compare: " << sets.size() << " sets x " << (last - first + 1)
              << " seeds in " << formatFixed(seconds, 1) << " s\n";
    for (const auto& row : comparison.rows)
        std::cout << "  " << row.name << ": escape " << formatFixed(100.0 * row.escape.estimate, 0)
                  << "% [" << formatFixed(100.0 * row.escape.low, 0) << ", "
                  << formatFixed(100.0 * row.escape.high, 0) << "], median steps "
                  << formatNumber(row.steps.median) << ", mean collisions "
                  << formatFixed(row.collisions.mean, 1) << ", mean backward moves "
                  << formatFixed(row.backwardMoves.mean, 1) << '\n';
    std::cout << "wrote " << (dir / "comparison.md").string() << ", comparison.csv, "
              << (comparison.episodes > 1 ? "learning_curve.csv, " : "")
              << "comparison.png, comparison.svg\n";
    return 0;
}

}  // namespace qnav::cli
