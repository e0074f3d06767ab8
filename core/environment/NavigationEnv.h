#pragma once
// The robot's world as a Gymnasium-style environment: a maze, its Box2D physics and the AmigoBot's
// sonar. reset() starts an episode on a fresh physics world at the maze's start pose and returns
// the first observation; step(action) executes L, R, F or B through the physics, senses again and
// says whether the episode ended (terminated: the robot's centre entered the exit region;
// truncated: the step limit) and whether the move collided. It knows nothing of learning: states,
// rewards and Q-values belong to the agent (core/learning/Agent.h); core/runner composes the two.
//
// The sonar noise draws from a generator the caller owns and passes in: a run has exactly one
// generator (docs/architecture.md, "Determinism"), shared by the environment's noise and the
// agent's choices, in the order the steps of docs/algorithm.md ask for them.

#include "core/common/Action.h"
#include "core/common/ParamDefaults.h"
#include "core/common/Rng.h"
#include "core/maze/Maze.h"
#include "core/physics/PhysicsWorld.h"
#include "core/robot/SonarModel.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

namespace qnav {

/// How the robot senses and moves. The action sizes, the sonar and the step limit act from the
/// next step; the physics settings from the next reset() (Box2D reproduces a run only from a
/// fresh world).
struct EnvironmentSettings {
    SonarSettings sonar;
    PhysicsSettings physics;
    double forwardMm = defaults::kForwardMm;    ///< action F
    double backwardMm = defaults::kBackwardMm;  ///< action B, the protective move
    double turnDeg = defaults::kTurnDeg;        ///< actions L and R
    int maxSteps = defaults::kMaxSteps;         ///< steps per episode before it is truncated
};

/// What the robot senses from where it stands.
struct Observation {
    SonarScan scan;              ///< every unit's reading and rays (rear units only on request)
    GroupedDistances distances;  ///< left, right, front in mm: what the learner sees
};

/// What one step did (Gymnasium's observation, terminated, truncated, plus the motion).
struct EnvironmentStep {
    Observation observation;  ///< sensed after the move
    bool terminated = false;  ///< the robot's centre entered the exit region
    bool truncated = false;   ///< the episode reached maxSteps without terminating
    bool collided = false;    ///< the move touched an obstacle it was not touching, or stalled
    int substeps = 0;         ///< physics sub-steps the move took
};

class NavigationEnv {
  public:
    /// `noise` is the run's generator: owned by the caller, it must outlive the environment.
    NavigationEnv(Maze maze, EnvironmentSettings settings, Rng& noise);
    ~NavigationEnv();
    NavigationEnv(const NavigationEnv&) = delete;
    NavigationEnv& operator=(const NavigationEnv&) = delete;

    const Maze& maze() const { return maze_; }
    /// New settings; see EnvironmentSettings for when each part acts.
    void setSettings(const EnvironmentSettings& settings);

    /// Starts an episode: a fresh physics world with the robot at the start pose, the step count
    /// and episode clock at zero, and the first sensing. With a seed, the generator is reseeded
    /// first (a new run); without, it goes on (the next episode of the same run).
    const Observation& reset(std::optional<std::uint64_t> seed = std::nullopt);
    /// Executes `action` (B is the protective backward move). `onSubstep`, if set, sees the
    /// robot's pose after every physics sub-step. Needs a reset() first.
    EnvironmentStep step(Action action, const std::function<void(const Pose2&)>& onSubstep = {});

    /// Ends the run: drops the episode's world (robotPose() is the start pose again), the Box2D
    /// counters and the last observation, which is empty until the next reset() senses again:
    /// nothing sensed elsewhere can be taken for a reading at the start.
    void endRun();
    bool hasEpisode() const { return world_ != nullptr; }
    /// The last observation (of reset() or step()); empty before the first reset().
    const Observation& observation() const { return observation_; }
    /// The robot's pose now; the start pose before the first reset().
    Pose2 robotPose() const;
    int stepCount() const { return stepCount_; }           ///< steps since reset()
    double episodeTimeS() const { return episodeTimeS_; }  ///< simulated seconds since reset()
    /// Physics work of every world so far (world steps, clear sub-steps, ray casts), for
    /// benchmarks.
    PhysicsCounters physicsCounters() const;
    /// Scans the rear units too (for drawing; they are never noisy, so the random sequence is
    /// the same either way). Switched on, the current observation gets its rear readings at
    /// once (a re-created run's last scan was taken without them).
    void setScanRear(bool on);
    /// A noise-free scan of all eight units from any pose in this maze, for drawing a past step.
    /// Uses no random numbers and changes nothing.
    SonarScan idealScanAt(const Pose2& pose) const;

  private:
    void sense();
    MotionResult execute(Action action, const std::function<void(const Pose2&)>& onSubstep);

    Maze maze_;
    EnvironmentSettings settings_;
    SonarModel sonar_;
    Rng& noise_;
    std::unique_ptr<PhysicsWorld> world_;
    PhysicsCounters retiredCounters_;  ///< Box2D work of earlier episodes' worlds
    Observation observation_;
    int stepCount_ = 0;
    double episodeTimeS_ = 0.0;
    bool scanRear_ = false;
};

}  // namespace qnav
