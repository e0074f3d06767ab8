#pragma once
// What the rows of a run's values are, for every view and file that names them: the encoding's
// states for the tabular learners, linear Q's features for linear Q (whose weights are kept as a
// table of feature rows, core/learning/LinearFeatures.h). The charts of Figs. 10 and 11 and the
// Q-table dock label their rows through this, so a learner without states shows what it has.

#include "core/learning/LinearFeatures.h"
#include "core/learning/StateEncoder.h"

#include <string>
#include <variant>

namespace qnav {

class Agent;

class ValueRows {
  public:
    /// The states of `encoder` (implicit: a tabular run's rows are its encoding's states).
    ValueRows(const StateEncoder& encoder)
        : rows_(encoder) {}  // NOLINT(google-explicit-constructor)
    explicit ValueRows(const LinearFeatures& features) : rows_(features) {}
    /// No rows: DQN's values are a network's outputs, not a table.
    ValueRows() = default;
    /// The rows of `agent`'s current learning run.
    static ValueRows of(const Agent& agent);

    /// Rows are the encoding's states (else linear Q's features).
    bool areStates() const { return std::holds_alternative<StateEncoder>(rows_); }
    /// Rows are linear Q's features.
    bool areFeatures() const { return std::holds_alternative<LinearFeatures>(rows_); }
    /// Linear Q's features, or nullptr when the rows are not features.
    const LinearFeatures* features() const { return std::get_if<LinearFeatures>(&rows_); }
    int count() const;
    /// Row `row` for a student: "[1 3 2]", "m m f [2 1 3]", "left near 400 mm".
    std::string label(int row) const;

  private:
    std::variant<std::monostate, StateEncoder, LinearFeatures> rows_;
};

}  // namespace qnav
