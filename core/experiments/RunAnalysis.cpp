#include "core/experiments/RunAnalysis.h"

#include "core/learning/QTable.h"
#include "core/runner/QTableCursor.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace qnav {

namespace {

/// Sliding-window maximum and minimum of many series at once (one monotonic queue per series and
/// side): each value enters and leaves each queue once.
class WindowRange {
  public:
    WindowRange(std::size_t entries, std::size_t window)
        : window_(std::max<std::size_t>(1, window)), max_(entries), min_(entries) {}

    /// Adds the values of step `index` and returns the largest range over the window ending there.
    double push(std::size_t index, const std::vector<double>& values) {
        double largest = 0.0;
        for (std::size_t e = 0; e < max_.size() && e < values.size(); ++e) {
            const double v = values[e];
            auto& hi = max_[e];
            auto& lo = min_[e];
            while (!hi.empty() && hi.back().second <= v)
                hi.pop_back();
            while (!lo.empty() && lo.back().second >= v)
                lo.pop_back();
            hi.emplace_back(index, v);
            lo.emplace_back(index, v);
            while (hi.front().first + window_ <= index)
                hi.pop_front();
            while (lo.front().first + window_ <= index)
                lo.pop_front();
            largest = std::max(largest, hi.front().second - lo.front().second);
        }
        return largest;
    }

  private:
    std::size_t window_;
    std::vector<std::deque<std::pair<std::size_t, double>>> max_, min_;
};

BackwardMoveSplit splitCounts(std::size_t steps, std::size_t splitStep, const auto& isBackwardAt) {
    BackwardMoveSplit split;
    split.splitStep = splitStep;
    for (std::size_t i = 0; i < steps; ++i) {
        const bool early = i + 1 <= splitStep;
        (early ? split.stepsBefore : split.stepsAfter) += 1;
        if (isBackwardAt(i))
            (early ? split.before : split.after) += 1;
    }
    return split;
}

}  // namespace

std::vector<double> trailingQRange(const History& history, int windowSteps) {
    if (windowSteps < 1)
        throw std::invalid_argument("trailingQRange: window below one step");
    std::vector<double> ranges;
    if (history.episodes().empty())
        return ranges;
    ranges.reserve(history.size());
    WindowRange window(history.startTables().front().values.size(),
                       static_cast<std::size_t>(windowSteps));
    for (QTableCursor cursor(history); cursor.advance();)
        ranges.push_back(window.push(cursor.stepsWalked() - 1, cursor.table().values()));
    return ranges;
}

std::vector<double> trailingQRange(const std::vector<std::vector<double>>& qPerStep,
                                   int windowSteps) {
    if (windowSteps < 1)
        throw std::invalid_argument("trailingQRange: window below one step");
    std::vector<double> ranges;
    if (qPerStep.empty())
        return ranges;
    ranges.reserve(qPerStep.size());
    WindowRange window(qPerStep.front().size(), static_cast<std::size_t>(windowSteps));
    for (std::size_t i = 0; i < qPerStep.size(); ++i)
        ranges.push_back(window.push(i, qPerStep[i]));
    return ranges;
}

std::optional<std::size_t> qSettleStep(const std::vector<double>& trailingRange,
                                       const SettleCriterion& criterion) {
    // A window that has not yet filled cannot show that the values stay put.
    if (trailingRange.size() < static_cast<std::size_t>(criterion.windowSteps))
        return std::nullopt;
    if (trailingRange.back() >= criterion.thresholdQ)
        return std::nullopt;
    for (std::size_t i = trailingRange.size(); i-- > 0;)
        if (trailingRange[i] >= criterion.thresholdQ)
            return i + 1;  // 1-based step i + 1
    return 0;
}

double BackwardMoveSplit::ratePer100Before() const {
    return stepsBefore ? 100.0 * before / static_cast<double>(stepsBefore) : 0.0;
}

double BackwardMoveSplit::ratePer100After() const {
    return stepsAfter ? 100.0 * after / static_cast<double>(stepsAfter) : 0.0;
}

BackwardMoveSplit backwardMovesAround(const History& history, std::size_t splitStep) {
    const auto& steps = history.steps();
    return splitCounts(steps.size(), splitStep,
                       [&](std::size_t i) { return steps[i].action == Action::Backward; });
}

BackwardMoveSplit backwardMovesAround(const std::vector<int>& actionCodes, std::size_t splitStep) {
    return splitCounts(actionCodes.size(), splitStep, [&](std::size_t i) {
        return actionCodes[i] == actionIndex(Action::Backward);
    });
}

namespace {
/// Greedy action of each state (first on ties).
void greedyActions(const QTable& q, std::vector<int>& out) {
    out.resize(static_cast<std::size_t>(q.stateCount()));
    for (int s = 0; s < q.stateCount(); ++s)
        out[static_cast<std::size_t>(s)] = firstGreedyActionIndex(q.row(s));
}

/// Fed the table before the run (step 0) and then the table after each step.
class GreedyTracker {
  public:
    void push(const QTable& q) {
        greedyActions(q, current_);
        if (step_ > 0 && current_ != previous_)
            lastChange_ = step_;
        ++step_;
        std::swap(current_, previous_);
    }
    std::size_t settleStep() const { return lastChange_; }

  private:
    std::vector<int> current_, previous_;
    std::size_t step_ = 0;
    std::size_t lastChange_ = 0;
};
}  // namespace

std::size_t greedyPolicySettleStep(const History& history) {
    GreedyTracker tracker;
    if (history.episodes().empty())
        return 0;
    tracker.push(QTable(history.startTables().front().values));
    for (QTableCursor cursor(history); cursor.advance();)
        tracker.push(cursor.table());
    return tracker.settleStep();
}

std::size_t greedyPolicySettleStep(const std::vector<std::vector<double>>& qPerStep) {
    GreedyTracker tracker;
    for (const auto& q : qPerStep)
        tracker.push(QTable(q));
    return tracker.settleStep();
}

double turnAlternationFraction(const History& history, std::size_t fromStep, std::size_t toStep) {
    std::size_t pairs = 0, alternations = 0;
    for (const auto& episode : history.episodes())
        for (std::size_t i = 1; i < episode.stepCount; ++i) {
            const std::size_t runStep =
                episode.firstStep + i + 1;  // 1-based step of the pair's end
            if (runStep < fromStep || runStep > toStep)
                continue;
            const Action previous = history.steps()[episode.firstStep + i - 1].action;
            const Action current = history.steps()[episode.firstStep + i].action;
            ++pairs;
            const bool leftRight = previous == Action::Left && current == Action::Right;
            const bool rightLeft = previous == Action::Right && current == Action::Left;
            if (leftRight || rightLeft)
                ++alternations;
        }
    return pairs ? static_cast<double>(alternations) / static_cast<double>(pairs) : 0.0;
}

EscapeSummary escapeSummary(const History& history) {
    EscapeSummary summary;
    summary.episodes = static_cast<int>(history.episodes().size());
    for (const auto& episode : history.episodes()) {
        if (!episode.escaped)
            continue;
        ++summary.escapedEpisodes;
        if (summary.firstEscapeEpisode)
            continue;
        summary.firstEscapeEpisode = episode.episode;
        summary.firstEscapeStepInEpisode = episode.stepCount;
        summary.firstEscapeRunStep = episode.firstStep + episode.stepCount;
    }
    return summary;
}

}  // namespace qnav
