#include "core/experiments/PaperFigureCsv.h"

#include <stdexcept>

#include "core/common/NumberFormat.h"
#include "core/formats/QTableFiles.h"
#include "core/runner/QTableCursor.h"

#include <functional>

namespace qnav {

namespace {

std::string qColumns(const StateEncoder& encoder, const std::vector<int>& states) {
    std::string out;
    for (int s : states)
        for (Action a : kLearnedActions)
            out += "," + qColumnName(encoder, s, a);
    return out;
}

std::vector<int> allStates(const StateEncoder& encoder) {
    std::vector<int> states(static_cast<std::size_t>(encoder.stateCount()));
    for (std::size_t s = 0; s < states.size(); ++s)
        states[s] = static_cast<int>(s);
    return states;
}

/// Writes row 0 (the table before the run) and one row per step through `row`.
void forEachTable(const History& history,
                  const std::function<void(std::size_t step, int episode, const QTable& q,
                                           const StepRecord*)>& row) {
    if (history.episodes().empty())
        return;
    if (!isTabular(history.valueReplayRule().learner))
        throw std::invalid_argument("the Q-value figures follow a Q-table of states; " +
                                    std::string(learnerName(history.valueReplayRule().learner)) +
                                    " has none");
    row(0, history.episodes().front().episode, QTable(history.startTables().front().values),
        nullptr);
    for (QTableCursor cursor(history); cursor.advance();)
        row(cursor.stepsWalked(), cursor.episode().episode, cursor.table(), &cursor.step());
}

}  // namespace

std::string trajectoryCsv(const History& history, std::size_t episodeIndex) {
    std::string out = "episode,step,x_m,y_m,heading_deg,action,collided,escaped\n";
    if (episodeIndex >= history.episodes().size())
        return out;
    const EpisodeRecord& episode = history.episodes()[episodeIndex];
    auto row = [&](std::size_t k, float x, float y, float heading, const StepRecord* step) {
        appendInteger(out, episode.episode);
        out += ',';
        appendInteger(out, static_cast<long long>(k));
        out += ',';
        appendNumber(out, x);
        out += ',';
        appendNumber(out, y);
        out += ',';
        appendNumber(out, heading);
        out += ',';
        if (step) {
            appendInteger(out, actionIndex(step->action));
            out += step->has(StepRecord::kCollided) ? ",1" : ",0";
            out += step->has(StepRecord::kEscaped) ? ",1" : ",0";
        } else {
            out += ",0,0";
        }
        out += '\n';
    };
    const auto& steps = history.steps();
    for (std::size_t k = 0; k <= episode.stepCount; ++k) {
        const StepRecord* step = k > 0 ? &steps[episode.firstStep + k - 1] : nullptr;
        if (k < episode.stepCount) {
            // The pose after k steps is the one the next decision was made from.
            const StepRecord& next = steps[episode.firstStep + k];
            row(k, next.xM, next.yM, next.headingDeg, step);
        } else {
            const Pose2 end = episode.finalPose();
            const double heading = wrappedHeadingDeg(end.headingRad);
            row(k, static_cast<float>(end.positionM.x()), static_cast<float>(end.positionM.y()),
                static_cast<float>(heading), step);
        }
    }
    return out;
}

std::string actionsCsv(const History& history) {
    std::string out = "step,episode,action,action_letter\n";
    for (QTableCursor cursor(history); cursor.advance();) {
        const StepRecord& record = cursor.step();
        appendInteger(out, static_cast<long long>(cursor.stepsWalked()));
        out += ',';
        appendInteger(out, cursor.episode().episode);
        out += ',';
        appendInteger(out, actionIndex(record.action));
        out += ',';
        out += actionLetter(record.action);
        out += '\n';
    }
    return out;
}

std::string qHistoryCsv(const History& history, const StateEncoder& encoder, int windowSteps) {
    const std::vector<double> ranges = trailingQRange(history, windowSteps);
    std::string out = "step,episode" + qColumns(encoder, allStates(encoder)) + ",largest_q_range_" +
                      std::to_string(windowSteps) + "\n";
    forEachTable(history, [&](std::size_t step, int episode, const QTable& q, const StepRecord*) {
        appendInteger(out, static_cast<long long>(step));
        out += ',';
        appendInteger(out, episode);
        for (double v : q.values()) {
            out += ',';
            appendNumber(out, v);
        }
        out += ',';
        if (step > 0)
            appendNumber(out, ranges[step - 1]);
        out += '\n';
    });
    return out;
}

std::string qStatesCsv(const History& history, const StateEncoder& encoder,
                       const std::vector<int>& states) {
    std::string out = "step,episode" + qColumns(encoder, states) + "\n";
    forEachTable(history, [&](std::size_t step, int episode, const QTable& q, const StepRecord*) {
        appendInteger(out, static_cast<long long>(step));
        out += ',';
        appendInteger(out, episode);
        for (int s : states)
            for (int a = 0; a < kLearnedActionCount; ++a) {
                out += ',';
                appendNumber(out, q.row(s)[static_cast<std::size_t>(a)]);
            }
        out += '\n';
    });
    return out;
}

}  // namespace qnav
