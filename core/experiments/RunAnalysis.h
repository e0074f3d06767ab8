#pragma once
// Numbers about one run that set it beside the paper's claims (Section V): when the Q-values
// settle (Figs. 10 and 11), how often the protective backward move appears before and after step
// 150 (Fig. 9), whether and when the robot got out, and two behaviour measures the classroom
// scenarios rely on (dithering L, R, L, R and turning in place).
//
// Steps are counted over the whole run, 1-based, in the order the history holds them (episodes
// one after another), the same x axis as the GUI's charts and the figures' CSV files.

#include "core/runner/History.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace qnav {

/// "The Q-values have settled": from some step on, no Q(s, a) moves by more than `thresholdQ`
/// within any `windowSteps` consecutive steps.
struct SettleCriterion {
    int windowSteps = 50;
    double thresholdQ = 0.5;
};

/// For each step i (0-based), the largest range (max - min) of any one Q(s, a) over the Q-tables
/// after steps i - windowSteps + 1 .. i (fewer at the start of the run). Runs in O(steps x
/// entries) with monotonic queues, so a 10^6-step history costs no more than one replay.
std::vector<double> trailingQRange(const History& history, int windowSteps);

/// The same from a table of Q-values per step (rows: steps, columns: Q(s, a) entries), e.g. read
/// back from fig10_q_history.csv.
std::vector<double> trailingQRange(const std::vector<std::vector<double>>& qPerStep,
                                   int windowSteps);

/// The 1-based step after which the Q-values stay settled: every trailing window ending at a
/// later step has a range below the threshold. 0 when they were never unsettled; nothing when the
/// last window is still above the threshold (or the run is shorter than one window).
std::optional<std::size_t> qSettleStep(const std::vector<double>& trailingRange,
                                       const SettleCriterion& criterion);

/// Protective backward moves in steps 1..splitStep and after it.
struct BackwardMoveSplit {
    std::size_t splitStep = 150;
    int before = 0;               ///< in steps 1..splitStep
    int after = 0;                ///< in steps splitStep + 1 .. end
    std::size_t stepsBefore = 0;  ///< how many steps there were before the split
    std::size_t stepsAfter = 0;
    /// Backward moves per 100 steps on each side (0 when a side has no steps).
    double ratePer100Before() const;
    double ratePer100After() const;
};
BackwardMoveSplit backwardMovesAround(const History& history, std::size_t splitStep = 150);
/// The same from the action code of every step (0 L, 1 R, 2 F, 3 B).
BackwardMoveSplit backwardMovesAround(const std::vector<int>& actionCodes,
                                      std::size_t splitStep = 150);

/// The 1-based step after which the greedy action of every state (argmax_a Q(s, a), the first
/// action on ties) no longer changes: the last step whose table has another greedy action than
/// the table before it. 0 when it never changed.
std::size_t greedyPolicySettleStep(const History& history);
/// The same from the tables before the run (row 0) and after each step (row k = step k).
std::size_t greedyPolicySettleStep(const std::vector<std::vector<double>>& qFromStepZero);

/// Dithering: of the pairs of consecutive steps (i - 1, i) within an episode with i in
/// fromStep..toStep (1-based, over the run), the fraction that are a left turn followed by a
/// right turn or the other way round (L R or R L). A robot driving its corridor scores near 0;
/// one swinging L, R, L, R in place near 1. 0 when there is no such pair.
double turnAlternationFraction(const History& history, std::size_t fromStep = 1,
                               std::size_t toStep = static_cast<std::size_t>(-1));

/// When the run's episodes ended.
struct EscapeSummary {
    int episodes = 0;
    int escapedEpisodes = 0;
    /// 1-based step within its episode at which the first escape happened.
    std::optional<std::size_t> firstEscapeStepInEpisode;
    /// Its episode (1-based) and its step counted over the whole run.
    std::optional<int> firstEscapeEpisode;
    std::optional<std::size_t> firstEscapeRunStep;
};
EscapeSummary escapeSummary(const History& history);

}  // namespace qnav
