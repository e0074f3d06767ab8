#include "core/experiments/PaperFindings.h"

#include "core/runner/QTableCursor.h"

#include <algorithm>

namespace qnav {

namespace {
std::vector<std::uint64_t> seedsOf(const BatchResult& batch) {
    std::vector<std::uint64_t> seeds;
    for (const auto& run : batch.runs)
        seeds.push_back(run.seed);
    return seeds;
}
}  // namespace

PaperRunContext paperRunContext(const BatchResult& batch, std::size_t runSteps) {
    if (batch.runs.empty())
        return {};
    const std::vector<EpisodeOutcome> outcomes = firstEpisodeOutcomes(batch);
    PaperRunContext context;
    static_cast<OutcomeSummary&>(context) = summariseOutcomes(outcomes, seedsOf(batch));
    context.firstSeed = batch.runs.front().seed;
    context.lastSeed = batch.runs.back().seed;
    for (const auto& o : outcomes)
        if (static_cast<std::size_t>(o.steps) < runSteps)
            ++context.seedsFaster;
    return context;
}

std::uint64_t medianRunSeed(const BatchResult& batch) {
    if (batch.runs.empty())
        return 1;
    return summariseOutcomes(firstEpisodeOutcomes(batch), seedsOf(batch)).typicalSeed;
}

PaperFindings analysePaperRun(const Simulation& simulation, const PaperReportOptions& options) {
    const History& history = simulation.history();
    PaperFindings f;
    f.steps = history.size();
    for (const auto& e : history.episodes())
        f.collisions += e.collisions;
    f.escape = escapeSummary(history);
    f.backward = backwardMovesAround(history, options.backwardSplitStep);
    f.trailingRange = trailingQRange(history, options.settle.windowSteps);
    f.qSettleStep = qSettleStep(f.trailingRange, options.settle);
    f.greedySettleStep = greedyPolicySettleStep(history);
    bool first = true;
    for (QTableCursor cursor(history); cursor.advance();)
        for (double v : cursor.table().values()) {
            f.minimumQ = first ? v : std::min(f.minimumQ, v);
            f.maximumQ = first ? v : std::max(f.maximumQ, v);
            first = false;
        }
    f.alternationBefore = turnAlternationFraction(history, 1, options.backwardSplitStep);
    f.alternationAfter = turnAlternationFraction(history, options.backwardSplitStep + 1);
    f.trajectoryEpisode = history.episodes().empty() ? 0 : history.episodes().size() - 1;
    return f;
}

}  // namespace qnav
