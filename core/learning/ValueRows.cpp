#include "core/learning/ValueRows.h"

#include "core/learning/Agent.h"

namespace qnav {

ValueRows ValueRows::of(const Agent& agent) {
    return isTabular(agent.learner()) ? ValueRows(agent.encoder())
                                      : ValueRows(agent.linearFeatures());
}

int ValueRows::count() const {
    if (const auto* encoder = std::get_if<StateEncoder>(&rows_))
        return encoder->stateCount();
    return std::get<LinearFeatures>(rows_).count();
}

std::string ValueRows::label(int row) const {
    if (const auto* encoder = std::get_if<StateEncoder>(&rows_))
        return stateVectorText(encoder->label(row));
    return std::get<LinearFeatures>(rows_).name(row);
}

}  // namespace qnav
