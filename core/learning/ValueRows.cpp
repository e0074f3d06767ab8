#include "core/learning/ValueRows.h"

#include "core/learning/Agent.h"

namespace qnav {

ValueRows ValueRows::of(const Agent& agent) {
    if (learnsNetwork(agent.learner()))
        return ValueRows();
    return isTabular(agent.learner()) ? ValueRows(agent.encoder())
                                      : ValueRows(agent.linearFeatures());
}

int ValueRows::count() const {
    if (const auto* encoder = std::get_if<StateEncoder>(&rows_))
        return encoder->stateCount();
    if (const auto* features = std::get_if<LinearFeatures>(&rows_))
        return features->count();
    return 0;
}

std::string ValueRows::label(int row) const {
    if (const auto* encoder = std::get_if<StateEncoder>(&rows_))
        return stateVectorText(encoder->label(row));
    if (const auto* features = std::get_if<LinearFeatures>(&rows_))
        return features->name(row);
    return {};
}

}  // namespace qnav
