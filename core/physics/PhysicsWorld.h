#pragma once
// The Box2D world of one episode: the maze's walls, boxes and cones as static fixtures, and the
// AmigoBot as a dynamic octagon driven by velocity over fixed sub-steps. Box2D reproduces a run
// only from a fresh world, so build a new PhysicsWorld for every episode. SI units: metres,
// radians, seconds. No Box2D type appears in this header.

#include "core/common/ParamDefaults.h"
#include "core/maze/Maze.h"
#include "core/robot/RayCaster.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <numbers>

namespace qnav {

struct PhysicsSettings {
    double stepHz = defaults::kPhysicsHz;  ///< fixed physics sub-step rate; never varies in a run
    double driveSpeedMPerS = defaults::kDriveSpeedMmPerS / 1000.0;  ///< forward and backward
    /// Turning in place: the run's default, as a run sets it.
    double turnSpeedRadPerS = defaults::kTurnSpeedDegPerS * std::numbers::pi / 180.0;
    int velocityIterations = 6;
    int positionIterations = 2;
    /// Moves that cannot touch anything skip Box2D's step: the body is moved through the same
    /// single-precision integration the step would do, bit for bit. Off: every sub-step is a
    /// Box2D step (the reference the equivalence tests compare against).
    bool kinematicClearMoves = true;
    /// Sonar rays ask the static shapes near them (a grid) instead of Box2D's world query. The
    /// distances are the same to the bit; off is the reference the equivalence tests use.
    bool indexedRayCasts = true;
};

/// What one commanded motion did.
struct MotionResult {
    bool collided = false;  ///< the body touched an obstacle it was not touching before, or stalled
    int substeps = 0;       ///< physics steps taken
    double distanceM =
        0.0;  ///< a drive: metres covered along the commanded direction (0 for a turn)
    double turnedRad = 0.0;  ///< a turn: radians turned in the commanded sense (0 for a drive)
};

/// Counts of the physics work done, for benchmarks.
struct PhysicsCounters {
    PhysicsCounters& operator+=(const PhysicsCounters& other) {
        worldSteps += other.worldSteps;
        clearSubsteps += other.clearSubsteps;
        clearanceTests += other.clearanceTests;
        rayCasts += other.rayCasts;
        return *this;
    }
    std::uint64_t worldSteps = 0;      ///< Box2D world steps (moves that could touch something)
    std::uint64_t clearSubsteps = 0;   ///< sub-steps of clear moves, integrated without a step
    std::uint64_t clearanceTests = 0;  ///< moves tested for clearance
    std::uint64_t rayCasts = 0;
};

class PhysicsWorld final : public RayCaster {
  public:
    PhysicsWorld(const Maze& maze, const PhysicsSettings& settings);
    ~PhysicsWorld() override;
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    double stepSeconds() const { return 1.0 / settings_.stepHz; }

    /// The robot's pose now (Box2D keeps it in single precision).
    Pose2 robotPose() const;
    /// Puts the robot at `pose` at rest, as Box2D's SetTransform does (for tests that compare
    /// two worlds move by move).
    void setRobotPose(const Pose2& pose);

    /// Drives straight for `distanceM` (negative: backward) at the drive speed; stops early on a
    /// collision. `onSubstep`, if set, sees the pose after each sub-step (for smooth drawing).
    MotionResult drive(double distanceM, const std::function<void(const Pose2&)>& onSubstep = {});
    /// Turns in place by `angleRad` (positive: counter-clockwise, left).
    MotionResult turn(double angleRad, const std::function<void(const Pose2&)>& onSubstep = {});

    double castRay(const Vec2& originM, const Vec2& direction, double maxRangeM) const override;

    /// True while the robot's body touches an obstacle.
    bool robotTouching() const;

    const PhysicsCounters& counters() const { return counters_; }

  private:
    struct Impl;
    MotionResult move(double linearM, double angularRad,
                      const std::function<void(const Pose2&)>& onSubstep);
    /// True when the body, swept over the whole commanded move from where it is, stays farther
    /// than Box2D's contact and continuous-collision distances (plus one sub-step) from every
    /// obstacle: the move cannot collide, and its Box2D steps would only integrate.
    bool moveIsClear(double linearM, double angularRad) const;
    PhysicsSettings settings_;
    std::unique_ptr<Impl> impl_;
    mutable PhysicsCounters counters_;
};

}  // namespace qnav
