#include "core/runner/PlaceMap.h"

#include "core/maze/ReachabilityGrid.h"
#include "core/robot/AmigoBot.h"
#include "core/runner/Simulation.h"

namespace qnav {

PlaceMap placeMapOf(const Simulation& sim, double headingRad, double cellM, const QTable* values) {
    PlaceMap map;
    map.cellM = cellM;
    map.headingRad = headingRad;
    // The robot's centre keeps half its width from every obstacle, as the validator's grid does.
    const ReachabilityGrid grid(sim.maze(), amigo::kWidthM / 2, cellM);
    if (!grid.checked())
        return map;
    // Only the maze itself: past its outer walls, beyond the exit, every place looks alike.
    Vec2 lowM, highM;
    sim.maze().bounds(lowM, highM);
    const Agent& agent = sim.agent();
    const LearnerKind learner = agent.learner();
    std::vector<double> phi(static_cast<std::size_t>(agent.linearFeatures().count()));
    for (int row = 0; row < grid.rows(); ++row)
        for (int column = 0; column < grid.columns(); ++column) {
            if (!grid.reached(column, row))
                continue;
            PlaceSample place;
            place.centreM = grid.centreOf(column, row);
            if (place.centreM.x() < lowM.x() || place.centreM.x() > highM.x() ||
                place.centreM.y() < lowM.y() || place.centreM.y() > highM.y())
                continue;
            const GroupedDistances seen = sim.idealScanAt({place.centreM, headingRad}).grouped();
            place.state = sim.encoder().encode(seen);
            if (values && isTabular(learner)) {
                const QRow q = values->row(place.state);
                place.q = {q[0], q[1], q[2]};
            } else if (values && learnsLinearWeights(learner)) {
                agent.linearFeatures().compute(seen.inWholeMillimetres(), phi);
                place.q = linearActionValues(values->values(), phi);
            } else {
                place.q = agent.actionValues(place.state, seen);
            }
            place.greedyAction = firstGreedyActionIndex(QRow(place.q));
            map.places.push_back(place);
        }
    return map;
}

}  // namespace qnav
