// The map of places: every place inside the maze the robot can reach, each with the state its
// encoding gives to the noise-free scan there and the learner's values for it; making it draws
// no random number and changes nothing of the run.
#include "core/config/ParamRegistry.h"
#include "core/runner/PlaceMap.h"
#include "core/runner/Simulation.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <set>

namespace qnav {
namespace {

TEST(PlaceMap, EveryPlaceHasTheStateOfItsScanAndTheTablesValues) {
    SimulationParams p;
    p.seed = 4;
    Simulation sim(testing::bundledMaze(), p);
    for (int i = 0; i < 300; ++i)
        sim.step();
    const double heading = degToRad(90.0);
    const PlaceMap map = placeMapOf(sim, heading, 0.1);
    ASSERT_GT(map.places.size(), 1000u);  // the spiral's corridors at 10 cm
    Vec2 low, high;
    sim.maze().bounds(low, high);
    std::set<int> states;
    for (const PlaceSample& place : map.places) {
        ASSERT_GE(place.centreM.x(), low.x());
        ASSERT_LE(place.centreM.y(), high.y());
        const GroupedDistances seen = sim.idealScanAt({place.centreM, heading}).grouped();
        ASSERT_EQ(place.state, sim.encoder().encode(seen));
        const QRow row = sim.qTable().row(place.state);
        ASSERT_EQ(place.q[0], row[0]);
        ASSERT_EQ(place.greedyAction, firstGreedyActionIndex(row));
        states.insert(place.state);
    }
    // Facing north in a square spiral, several of the six rank states occur, far apart: the
    // aliasing the map is there to show.
    EXPECT_GE(states.size(), 4u);
    // A table of another moment gives that moment's values.
    QTable other(6);
    other.setValue(0, Action::Right, 9.0);
    const PlaceMap past = placeMapOf(sim, heading, 0.1, &other);
    for (const PlaceSample& place : past.places)
        ASSERT_EQ(place.q[1], place.state == 0 ? 9.0 : 0.0);
}

TEST(PlaceMap, MakingItChangesNothingOfTheRun) {
    for (const char* learner : {"q_learning", "linear_q", "dqn"}) {
        SCOPED_TRACE(learner);
        SimulationParams p = *setParameter(SimulationParams{}, "learner", learner);
        Simulation a(testing::bundledMaze(), p), b(testing::bundledMaze(), p);
        for (int i = 0; i < 200; ++i) {
            if (i % 50 == 0) {
                EXPECT_FALSE(placeMapOf(a, degToRad(i), 0.2).places.empty());
            }
            const StepRecord ra = a.step(), rb = b.step();
            ASSERT_EQ(ra.update, rb.update);
            ASSERT_EQ(ra.xM, rb.xM);
        }
    }
}

}  // namespace
}  // namespace qnav
