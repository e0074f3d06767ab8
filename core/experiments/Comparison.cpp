#include "core/experiments/Comparison.h"

#include "core/common/NumberFormat.h"

#include <sstream>

namespace qnav {

namespace {

/// "242 [199, 338]": the median and the quartiles.
std::string medianAndQuartiles(const Quartiles& q) {
    return formatNumber(q.median) + " [" + formatNumber(q.lower) + ", " + formatNumber(q.upper) +
           "]";
}

void appendQuartiles(std::string& out, const Quartiles& q) {
    for (double v :
         {q.minimum, q.lowDecile, q.lower, q.median, q.upper, q.highDecile, q.maximum, q.mean}) {
        out += ',';
        appendNumber(out, v);
    }
}

std::string quartileHeader(const std::string& prefix) {
    std::string out;
    for (const char* part : {"min", "p10", "q1", "median", "q3", "p90", "max", "mean"})
        out += "," + prefix + "_" + part;
    return out;
}

/// CSV field: quoted when it holds a comma or a quote.
std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos)
        return text;
    std::string out = "\"";
    for (char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

ComparisonRow summariseBatch(const ComparedSet& set, const BatchResult& batch) {
    ComparisonRow row;
    static_cast<OutcomeSummary&>(row) = summariseOutcomes(firstEpisodeOutcomes(batch));
    row.name = set.name;
    row.title = set.title;
    row.maxSteps = set.params.maxSteps;
    std::size_t episodes = 0;
    for (const auto& run : batch.runs)
        episodes = std::max(episodes, run.episodes.size());
    for (std::size_t e = 0; e < episodes; ++e) {
        const OutcomeSummary episode = episodeSummary(batch, e);
        row.escapePerEpisode.push_back(episode.escape);
        row.stepsPerEpisode.push_back(episode.steps);
    }
    return row;
}

Comparison runComparison(const Maze& maze, const std::string& mazeFile,
                         const std::vector<ComparedSet>& sets, std::uint64_t firstSeed,
                         std::uint64_t lastSeed, unsigned threads,
                         const std::function<void(std::size_t, std::size_t)>& onProgress) {
    Comparison comparison;
    comparison.mazeFile = mazeFile;
    comparison.mazeName = maze.name;
    comparison.firstSeed = firstSeed;
    comparison.lastSeed = lastSeed;
    for (const auto& set : sets)
        comparison.episodes = std::max(comparison.episodes, set.params.episodes);
    const std::size_t perSet = static_cast<std::size_t>(lastSeed - firstSeed) + 1;
    const std::size_t total = perSet * sets.size();
    for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::size_t offset = i * perSet;
        const BatchResult batch = runBatch(maze, sets[i].params, firstSeed, lastSeed, threads,
                                           [&](std::size_t done, std::size_t) {
                                               if (onProgress)
                                                   onProgress(offset + done, total);
                                           });
        comparison.rows.push_back(summariseBatch(sets[i], batch));
    }
    return comparison;
}

std::string comparisonCsv(const Comparison& comparison) {
    std::string out = "preset,title,runs,escaped,escape_rate,escape_ci95_low,escape_ci95_high" +
                      quartileHeader("steps") + quartileHeader("escaped_steps") +
                      quartileHeader("collisions") + quartileHeader("backward_moves") +
                      ",max_steps\n";
    for (const auto& row : comparison.rows) {
        out += csvField(row.name) + ',' + csvField(row.title) + ',';
        appendInteger(out, static_cast<long long>(row.escape.trials));
        out += ',';
        appendInteger(out, static_cast<long long>(row.escape.successes));
        for (double v : {row.escape.estimate, row.escape.low, row.escape.high}) {
            out += ',';
            appendNumber(out, v);
        }
        appendQuartiles(out, row.steps);
        appendQuartiles(out, row.escapedSteps);
        appendQuartiles(out, row.collisions);
        appendQuartiles(out, row.backwardMoves);
        out += ',';
        appendInteger(out, row.maxSteps);
        out += '\n';
    }
    return out;
}

std::string learningCurveCsv(const Comparison& comparison) {
    std::string out = "episode";
    for (const auto& row : comparison.rows)
        for (const char* part : {"_escape_rate", "_steps_q1", "_steps_median", "_steps_q3"})
            out += "," + csvField(row.name + part);
    out += '\n';
    for (int e = 0; e < comparison.episodes; ++e) {
        appendInteger(out, e + 1);
        for (const auto& row : comparison.rows) {
            const auto index = static_cast<std::size_t>(e);
            if (index >= row.stepsPerEpisode.size()) {
                out += ",,,,";
                continue;
            }
            const auto& q = row.stepsPerEpisode[index];
            for (double v : {row.escapePerEpisode[index].estimate, q.lower, q.median, q.upper}) {
                out += ',';
                appendNumber(out, v);
            }
        }
        out += '\n';
    }
    return out;
}

std::string comparisonMarkdown(const Comparison& c) {
    std::ostringstream md;
    const std::size_t runs = static_cast<std::size_t>(c.lastSeed - c.firstSeed) + 1;
    md << "# Comparison on " << c.mazeName << "\n\n"
       << "Maze `" << c.mazeFile << "`, seeds " << c.firstSeed << " to " << c.lastSeed << " ("
       << runs << " runs per set), " << c.episodes << " episode(s) per run"
       << (c.episodes > 1 ? ", the Q-table kept between episodes" : "") << ".\n\n"
       << "| set | got out | escape rate (Wilson 95% CI) | steps to exit: median [Q1, Q3] | "
          "steps of the runs that got out | collisions: mean, median [Q1, Q3] | backward "
          "moves: mean, median [Q1, Q3] |\n|---|---|---|---|---|---|---|\n";
    for (const auto& row : c.rows)
        md << "| " << row.name << " | " << row.escape.successes << "/" << row.escape.trials << " | "
           << formatPercent(row.escape.estimate) << " (" << formatPercent(row.escape.low) << " to "
           << formatPercent(row.escape.high) << ") | " << medianAndQuartiles(row.steps) << " | "
           << (row.escapedSteps.count ? medianAndQuartiles(row.escapedSteps) : std::string("none"))
           << " | " << formatFixed(row.collisions.mean, 1) << ", "
           << medianAndQuartiles(row.collisions) << " | " << formatFixed(row.backwardMoves.mean, 1)
           << ", " << medianAndQuartiles(row.backwardMoves) << " |\n";
    md << "\nAll numbers describe episode 1 of each seed. Steps to exit count a run that did not "
          "get out as its step limit ("
       << (c.rows.empty() ? 0 : c.rows.front().maxSteps)
       << " unless a set says otherwise), so a median at the limit means at least half the runs "
          "failed. Quartiles interpolate between order statistics (type 7, as R and NumPy). A "
          "collision is a move blocked by an obstacle; a backward move is the protection move.\n\n";

    if (c.rows.size() > 1) {
        const auto& base = c.rows.front();
        std::string lower, higher;
        for (std::size_t i = 1; i < c.rows.size(); ++i) {
            const auto& row = c.rows[i];
            if (row.escape.high < base.escape.low)
                lower += (lower.empty() ? "" : ", ") + row.name;
            if (row.escape.low > base.escape.high)
                higher += (higher.empty() ? "" : ", ") + row.name;
        }
        md << "Against `" << base.name << "` (the first set), the escape rate is clearly lower "
           << "(the 95% intervals do not overlap) for " << (lower.empty() ? "none" : lower)
           << ", and clearly higher for " << (higher.empty() ? "none" : higher) << ".\n\n";
    }

    if (c.episodes > 1) {
        md << "## Learning curve: median steps per episode [Q1, Q3]\n\n| episode |";
        for (const auto& row : c.rows)
            md << ' ' << row.name << " |";
        md << "\n|---|";
        for (std::size_t i = 0; i < c.rows.size(); ++i)
            md << "---|";
        md << '\n';
        for (int e = 0; e < c.episodes; ++e) {
            md << "| " << e + 1 << " |";
            for (const auto& row : c.rows) {
                const auto index = static_cast<std::size_t>(e);
                md << ' '
                   << (index < row.stepsPerEpisode.size()
                           ? medianAndQuartiles(row.stepsPerEpisode[index]) + " (" +
                                 formatPercent(row.escapePerEpisode[index].estimate) + " out)"
                           : std::string("-"))
                   << " |";
            }
            md << '\n';
        }
        md << "\nEach episode starts at the start pose with the Q-table the previous one left; "
              "steps per episode count a failed episode as its step limit.\n\n";
    }

    md << "## The sets\n\n";
    for (const auto& row : c.rows)
        md << "- **" << row.name << "**" << (row.title.empty() ? "" : ": " + row.title) << "\n";
    md << "\nFigure: `comparison.png` and `comparison.svg`; numbers: `comparison.csv`"
       << (c.episodes > 1 ? " and `learning_curve.csv`" : "") << ".\n";
    return md.str();
}

}  // namespace qnav
