#pragma once
// Eligibility traces over a Q-table, for Q(lambda) and SARSA(lambda): every entry the episode
// visited keeps a trace that decays by beta * lambda per learning step, and each update moves
// every traced entry by the same TD step times its trace, so a reward reaches back along the
// path that led to it. The agent and the history's replay (core/runner/QTableCursor.h) run the
// same code, so a table rebuilt from the history is the agent's to the bit.
//
// The decay is applied lazily, at the next learning step, just before that step's entry is
// marked: decay(factor) then mark(). Watkins' cut for Q(lambda) is a decay by 0 there when the
// action taken was not greedy, judged on the table the action was drawn from.

#include "core/common/Action.h"

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace qnav {

/// How a visit marks its trace.
enum class TraceKind {
    Replacing,     ///< e(s, a) <- 1
    Accumulating,  ///< e(s, a) <- e(s, a) + 1
};
std::string_view traceKindName(TraceKind k);

class EligibilityTraces {
  public:
    /// Traces for a table of `valueCount` entries (states times three actions), all zero.
    explicit EligibilityTraces(std::size_t valueCount = 0) : traces_(valueCount, 0.0) {}

    /// Every trace zero (a new episode).
    void clear();
    /// Every trace multiplied by `factor` (beta * lambda; 0 is Watkins' cut). Traces that fall
    /// below kNegligible are dropped, so a step costs as many entries as are really eligible.
    void decay(double factor);
    /// The entry `index` (qTableIndex) visited now.
    void mark(std::size_t index, TraceKind kind);
    /// values[i] += step * e(i) for every traced entry i, in the order they were first marked.
    void addTo(std::span<double> values, double step) const;

    double trace(std::size_t index) const { return traces_[index]; }
    /// The entries with a trace, in the order they were first marked since the last clear.
    std::span<const std::size_t> active() const { return active_; }
    std::size_t size() const { return traces_.size(); }

    /// A trace this small moves its value by less than a millionth of the step: dropped.
    static constexpr double kNegligible = 1e-6;

  private:
    std::vector<double> traces_;
    std::vector<std::size_t> active_;
};

}  // namespace qnav
