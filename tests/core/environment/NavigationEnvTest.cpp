// The environment on its own, as a Gymnasium-style reset/step: observations, terminated and
// truncated, collisions, the shared generator, and when its settings act.
#include "core/environment/NavigationEnv.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

using testing::corridorToExit;

EnvironmentSettings noiseless() {
    EnvironmentSettings settings;
    settings.sonar.noiseSigmaMm = 0.0;
    return settings;
}

TEST(NavigationEnv, ResetSensesAtTheStartPose) {
    Rng rng(1);
    NavigationEnv env(corridorToExit(5.0), noiseless(), rng);
    EXPECT_FALSE(env.hasEpisode());
    const Observation& first = env.reset();
    EXPECT_TRUE(env.hasEpisode());
    EXPECT_EQ(env.stepCount(), 0);
    EXPECT_EQ(env.robotPose().positionM, Vec2(0.0, 0.0));
    // The side walls are 600 mm from the centre; the side sonars sit 100 mm off it.
    EXPECT_NEAR(first.distances.leftMm, 500.0, 1.0);
    EXPECT_NEAR(first.distances.rightMm, 500.0, 1.0);
    // The front cones' outer rays meet the side walls: 570 mm / sin 30 deg.
    EXPECT_NEAR(first.distances.frontMm, 1140.0, 2.0);
}

TEST(NavigationEnv, ForwardStepsUntilTheExitTerminate) {
    Rng rng(1);
    NavigationEnv env(corridorToExit(0.35), noiseless(), rng);
    env.reset();
    EnvironmentStep step = env.step(Action::Forward);
    EXPECT_FALSE(step.terminated);
    EXPECT_FALSE(step.collided);
    EXPECT_GT(step.substeps, 0);
    EXPECT_NEAR(env.robotPose().positionM.y(), 0.1, 1e-3);
    for (int i = 0; i < 3; ++i)
        step = env.step(Action::Forward);
    EXPECT_TRUE(step.terminated);  // y = 0.4: the centre is in the exit from 0.35 on
    EXPECT_FALSE(step.truncated);
    EXPECT_EQ(env.stepCount(), 4);
}

TEST(NavigationEnv, TheStepLimitTruncates) {
    Rng rng(1);
    EnvironmentSettings settings = noiseless();
    settings.maxSteps = 3;
    NavigationEnv env(corridorToExit(5.0), settings, rng);
    env.reset();
    EXPECT_FALSE(env.step(Action::Left).truncated);
    EXPECT_FALSE(env.step(Action::Right).truncated);
    const EnvironmentStep last = env.step(Action::Left);
    EXPECT_TRUE(last.truncated);
    EXPECT_FALSE(last.terminated);
}

TEST(NavigationEnv, BackingIntoAWallCollides) {
    Rng rng(1);
    Maze maze = corridorToExit(5.0);
    maze.walls.push_back({{-0.6, -0.25}, {0.6, -0.25}});  // 80 mm behind the rear of the body
    NavigationEnv env(maze, noiseless(), rng);
    env.reset();
    EXPECT_TRUE(env.step(Action::Backward).collided);
}

TEST(NavigationEnv, TheNoiseDrawsFromTheCallersGenerator) {
    EnvironmentSettings settings;
    settings.sonar.noiseSigmaMm = 50.0;
    Rng a(5), b(5);
    NavigationEnv envA(corridorToExit(5.0), settings, a), envB(corridorToExit(5.0), settings, b);
    const GroupedDistances first = envA.reset().distances;
    EXPECT_EQ(first.leftMm, envB.reset().distances.leftMm);
    b.next();  // the caller's own draw shifts what the environment senses next
    EXPECT_NE(envA.step(Action::Left).observation.distances.leftMm,
              envB.step(Action::Left).observation.distances.leftMm);
    // reset(seed) reseeds: the first observation of seed 5 again.
    EXPECT_EQ(envA.reset(5).distances.leftMm, first.leftMm);
}

TEST(NavigationEnv, PhysicsSettingsActFromTheNextReset) {
    Rng rng(1);
    NavigationEnv env(corridorToExit(5.0), noiseless(), rng);
    env.reset();
    const int substepsBefore = env.step(Action::Forward).substeps;
    EnvironmentSettings faster = noiseless();
    faster.physics.driveSpeedMPerS = 1.0;
    env.setSettings(faster);
    EXPECT_EQ(env.step(Action::Forward).substeps, substepsBefore);  // the world keeps its speed
    env.reset();
    EXPECT_LT(env.step(Action::Forward).substeps, substepsBefore);
}

TEST(NavigationEnv, EndRunPutsTheRobotBackAtTheStart) {
    Rng rng(1);
    NavigationEnv env(corridorToExit(5.0), noiseless(), rng);
    env.reset();
    env.step(Action::Forward);
    const PhysicsCounters counters = env.physicsCounters();
    EXPECT_GT(counters.worldSteps + counters.clearSubsteps, 0u);
    EXPECT_GT(env.observation().distances.frontMm, 0.0);
    env.endRun();
    EXPECT_FALSE(env.hasEpisode());
    EXPECT_EQ(env.observation().distances.frontMm, 0.0);  // no reading from where it was
    EXPECT_EQ(env.robotPose().positionM, Vec2(0.0, 0.0));
    EXPECT_EQ(env.physicsCounters().worldSteps, 0u);
    EXPECT_EQ(env.physicsCounters().clearSubsteps, 0u);
}

}  // namespace
}  // namespace qnav
