// The two shortcuts past Box2D's world change nothing: a move that cannot touch
// anything is integrated without a world step, and sonar rays ask the static shapes on a grid
// instead of the world's tree. Each is run here beside the plain Box2D path on every bundled maze,
// decision by decision, and must give the same poses, collisions and ranges to the bit (a move on
// its own must land within 1e-6 m and 1e-6 rad; the paths do not differ at all).
#include "core/physics/PhysicsWorld.h"

#include "core/common/Rng.h"
#include "core/robot/SonarModel.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>

namespace qnav {
namespace {

PhysicsSettings plainBox2D() {
    PhysicsSettings settings;
    settings.kinematicClearMoves = false;
    settings.indexedRayCasts = false;
    return settings;
}

/// L, R, F or B at random, forward twice as often: a walk that drives into walls often enough to
/// collide hundreds of times.
MotionResult randomMove(PhysicsWorld& world, Rng& choice) {
    switch (choice.uniformIndex(5)) {
        case 0:
            return world.turn(degToRad(15.0));
        case 1:
            return world.turn(-degToRad(15.0));
        case 2:
            return world.drive(-0.1);
        default:
            return world.drive(0.1);
    }
}

struct Totals {
    int moves = 0;
    int collisions = 0;
    std::uint64_t clearSubsteps = 0;
};

/// Runs `moves` random moves in both worlds and compares them after each.
Totals compare(const Maze& maze, std::uint64_t seed, int moves) {
    PhysicsWorld fast(maze, PhysicsSettings{});
    PhysicsWorld plain(maze, plainBox2D());
    const SonarModel sonar(SonarSettings{});
    Rng choiceA(seed), choiceB(seed), unusedA(0), unusedB(0);
    Totals totals;
    for (int i = 0; i < moves; ++i) {
        const MotionResult a = randomMove(fast, choiceA);
        const MotionResult b = randomMove(plain, choiceB);
        const Pose2 pa = fast.robotPose(), pb = plain.robotPose();
        EXPECT_EQ(a.collided, b.collided) << "move " << i;  // never a skipped contact
        EXPECT_EQ(a.substeps, b.substeps) << "move " << i;
        EXPECT_EQ(pa.positionM.x(), pb.positionM.x()) << "move " << i;
        EXPECT_EQ(pa.positionM.y(), pb.positionM.y()) << "move " << i;
        EXPECT_EQ(pa.headingRad, pb.headingRad) << "move " << i;
        const SonarScan sa = sonar.scan(fast, pa, unusedA, true);
        const SonarScan sb = sonar.scan(plain, pb, unusedB, true);
        for (std::size_t u = 0; u < sa.units.size(); ++u)
            for (std::size_t r = 0; r < kMaxRaysPerCone; ++r)
                EXPECT_EQ(std::bit_cast<std::uint32_t>(sa.units[u].rayRangeMm[r]),
                          std::bit_cast<std::uint32_t>(sb.units[u].rayRangeMm[r]))
                    << "move " << i << " unit " << u << " ray " << r;
        if (::testing::Test::HasFailure())
            break;
        ++totals.moves;
        totals.collisions += a.collided ? 1 : 0;
    }
    totals.clearSubsteps = fast.counters().clearSubsteps;
    EXPECT_EQ(plain.counters().clearSubsteps, 0u);
    return totals;
}

/// With the default settings the shortcuts change no bit of a whole run on the bundled mazes
/// (which is why steps.csv kept its bytes): a stronger check than the move-by-move one below.
TEST(FastPathEquivalence, EveryBundledMazeGivesTheSameMovesAndRanges) {
    int moves = 0, collisions = 0;
    std::uint64_t clearSubsteps = 0;
    for (const char* name : {"spiral.json", "field-test.json", "tight-spiral.json",
                             "long-spiral.json", "corridor-turns.json", "open-room.json"}) {
        SCOPED_TRACE(name);
        const Totals totals = compare(testing::bundledMaze(name), 11, 2000);
        moves += totals.moves;
        collisions += totals.collisions;
        clearSubsteps += totals.clearSubsteps;
    }
    EXPECT_EQ(moves, 12000);  // over 10^4 decisions
    // Both kinds of move were exercised: hundreds of collisions, and most moves clear.
    EXPECT_GT(collisions, 200);
    EXPECT_GT(clearSubsteps, 12000u * 5);
}

/// Move by move from the same pose (the plain world is put where the fast one is before each
/// move): every move the fast path takes lands where Box2D's sub-steps land, and Box2D finds no
/// contact on it. Whole runs may part in the last bits once a later move touches a wall, since
/// Box2D's contact order depends on how its broad phase was updated; so a move on its own must
/// land within 1e-6 m and 1e-6 rad.
void compareMoveByMove(const Maze& maze, const PhysicsSettings& settings, std::uint64_t seed,
                       int moves, int& fastMoves) {
    PhysicsSettings plainSettings = settings;
    plainSettings.kinematicClearMoves = false;
    plainSettings.indexedRayCasts = false;
    PhysicsWorld fast(maze, settings), plain(maze, plainSettings);
    Rng choiceA(seed), choiceB(seed);
    for (int i = 0; i < moves; ++i) {
        plain.setRobotPose(fast.robotPose());
        const std::uint64_t clearBefore = fast.counters().clearSubsteps;
        const MotionResult a = randomMove(fast, choiceA);
        const MotionResult b = randomMove(plain, choiceB);
        if (fast.counters().clearSubsteps == clearBefore)
            continue;  // both took Box2D's steps
        ++fastMoves;
        ASSERT_FALSE(b.collided) << "move " << i << ": the fast path skipped a contact";
        ASSERT_FALSE(a.collided) << "move " << i;
        ASSERT_EQ(a.substeps, b.substeps) << "move " << i;
        const Pose2 pa = fast.robotPose(), pb = plain.robotPose();
        ASSERT_NEAR(pa.positionM.x(), pb.positionM.x(), 1e-6) << "move " << i;
        ASSERT_NEAR(pa.positionM.y(), pb.positionM.y(), 1e-6) << "move " << i;
        ASSERT_NEAR(pa.headingRad, pb.headingRad, 1e-6) << "move " << i;
    }
}

TEST(FastPathEquivalence, ClearMovesLandWhereBox2DLandsAtAnySpeed) {
    PhysicsSettings quick;  // fast wheels and a coarse rate: a sub-step travels 0.1 m
    quick.driveSpeedMPerS = 2.0;
    quick.turnSpeedRadPerS = 5.0;
    quick.stepHz = 20.0;
    PhysicsSettings fine;  // slow wheels and a fine rate: many short sub-steps
    fine.driveSpeedMPerS = 0.2;
    fine.turnSpeedRadPerS = 0.5;
    fine.stepHz = 240.0;
    int fastMoves = 0;
    for (const PhysicsSettings& settings : {PhysicsSettings{}, quick, fine})
        for (const char* name : {"tight-spiral.json", "field-test.json", "open-room.json"}) {
            SCOPED_TRACE(name);
            compareMoveByMove(testing::bundledMaze(name), settings, 5, 1500, fastMoves);
        }
    EXPECT_GT(fastMoves, 5000);
}

TEST(FastPathEquivalence, RaysFromAnywhereFindTheSameEcho) {
    // Origins inside and outside the maze, any direction, short and long rays: the grid walk
    // must find exactly the distance Box2D's world query finds.
    PhysicsSettings plainRays;
    plainRays.indexedRayCasts = false;
    Rng rng(3);
    int hits = 0;
    for (const char* name : {"spiral.json", "field-test.json", "long-spiral.json"}) {
        const Maze maze = testing::bundledMaze(name);
        const PhysicsWorld indexed(maze, PhysicsSettings{}), plain(maze, plainRays);
        for (int i = 0; i < 20000; ++i) {
            const Vec2 origin{-8.0 + 16.0 * rng.uniform01(), -8.0 + 16.0 * rng.uniform01()};
            const Vec2 direction = unitVector(2.0 * 3.141592653589793 * rng.uniform01());
            const double rangeM = 0.01 + 10.0 * rng.uniform01();
            const double a = indexed.castRay(origin, direction, rangeM);
            const double b = plain.castRay(origin, direction, rangeM);
            ASSERT_EQ(a, b) << name << " ray " << i;
            hits += a < rangeM ? 1 : 0;
        }
    }
    EXPECT_GT(hits, 8000);  // many rays meet something (the origins spread beyond the mazes)
}

}  // namespace
}  // namespace qnav
