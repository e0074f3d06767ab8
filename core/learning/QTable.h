#pragma once
#include "core/common/Action.h"

#include <span>
#include <vector>

namespace qnav {

/// Where Q(s, a) lies in a whole table's values: row-major, row s holding Q(s, L), Q(s, R),
/// Q(s, F). The one statement of the layout, for the table and for whatever is kept per entry.
constexpr std::size_t qTableIndex(int state, int action) {
    return static_cast<std::size_t>(state) * kLearnedActionCount + static_cast<std::size_t>(action);
}

/// A row of Q-values, Q(s, L), Q(s, R), Q(s, F): the greedy rule, in one place for the learner's
/// policies, the analysis and every view that marks the greedy action.
using QRow = std::span<const double, kLearnedActionCount>;
/// The row's largest Q-value.
double rowMaximum(QRow q);
/// Whether `a` has the row's largest Q-value (on ties, each of the tied actions does).
bool isGreedyAction(QRow q, Action a);
/// The greedy action's index in the row, the first on ties (L before R before F).
int firstGreedyActionIndex(QRow q);

/// Q(s, a) for every state of an encoding and the three learned actions, zero-initialised as the
/// paper says. Row-major: row s holds Q(s, L), Q(s, R), Q(s, F).
class QTable {
  public:
    explicit QTable(int stateCount = 6)
        : values_(static_cast<std::size_t>(stateCount) * kLearnedActionCount, 0.0) {}
    /// A table of these values (row-major, a whole number of rows; std::invalid_argument if not).
    explicit QTable(std::vector<double> values);

    int stateCount() const { return static_cast<int>(values_.size() / kLearnedActionCount); }
    double value(int state, Action a) const { return values_[offset(state, a)]; }
    void setValue(int state, Action a, double q) { values_[offset(state, a)] = q; }
    QRow row(int state) const {
        return QRow(values_.data() + offset(state, Action::Left), kLearnedActionCount);
    }
    double rowMax(int state) const;
    /// All values, row-major, for writers and the GUI.
    const std::vector<double>& values() const { return values_; }
    /// All values to change at once (the trace and linear updates, and their replay).
    std::vector<double>& mutableValues() { return values_; }
    bool operator==(const QTable&) const = default;

  private:
    std::size_t offset(int state, Action a) const { return qTableIndex(state, actionIndex(a)); }
    std::vector<double> values_;
};

}  // namespace qnav
