#pragma once
// The episode runner of DESIGN.md section 2: sense, group, encode, protect, choose, act, observe,
// reward, update, decay tau. It owns one run: the maze, the parameters, the single random
// generator, the Q-table, the physics world of the current episode and the history.
//
// Environment and agent are kept apart Gymnasium-style: the physics world and the sonar model
// produce observations (three distances); the learning part (encoder, rewards, policy, update
// rule) sees only those numbers.

#include "core/maze/Maze.h"
#include "core/physics/PhysicsWorld.h"
#include "core/robot/SonarModel.h"
#include "core/sim/History.h"
#include "core/sim/SimulationParams.h"

#include <functional>
#include <memory>

namespace qnav {

/// Everything about the last decision, for the GUI's "This step" panel and for tests.
struct DecisionDetail {
    StepRecord record;
    ActionProbabilities probabilities{};  ///< P(a | s) under the policy (zeros on protection)
    double qBefore = 0.0;
    double bootstrap = 0.0;   ///< value of s' the target used (0 when terminated)
    double target = 0.0;      ///< r + beta * bootstrap
    int rankState = 0;        ///< rank part of the state (rewards are indexed by it)
    bool terminated = false;  ///< reached the exit
    bool truncated = false;   ///< reached max_steps
};

class Simulation {
  public:
    Simulation(Maze maze, SimulationParams params);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    const Maze& maze() const { return maze_; }
    const SimulationParams& params() const { return params_; }
    const StateEncoder& encoder() const { return encoder_; }

    /// Changes parameters that take effect at once (rates, distances, rewards, policy...).
    /// Those marked needsReset in the registry (seed, encoding, tau0, ...) are stored but act only
    /// from the next resetLearning(); returns false if any such key changed.
    bool updateParams(const SimulationParams& params);

    /// Fresh start: zero Q-table, tau = tau0, generator reseeded, history cleared.
    void resetLearning();
    /// Abandons the current episode (if any) and starts the next one on a fresh physics world,
    /// keeping the Q-table and tau.
    void restartEpisode();
    /// Replaces the Q-table (e.g. imported); must have the encoding's state count.
    void setQTable(const QTable& table);
    /// Replaces the Boltzmann temperature (e.g. carried over to a rebuilt simulation).
    void setTau(double tau) { tau_ = tau; }

    /// One decision step. Starts the next episode first if none is running. `onSubstep` sees the
    /// robot's pose after every physics sub-step; `detail` receives the whole decision.
    StepRecord step(const std::function<void(const Pose2&)>& onSubstep = {},
                    DecisionDetail* detail = nullptr);

    /// Runs the current episode to its end.
    const EpisodeRecord& runEpisode();
    /// Runs every remaining episode of params().episodes.
    void runAll();

    bool episodeRunning() const { return episodeRunning_; }
    /// True when params().episodes episodes have ended.
    bool allEpisodesDone() const;
    int episodeNumber() const { return episodeNumber_; }  ///< 1-based; 0 before the first
    int stepInEpisode() const { return stepInEpisode_; }
    double tau() const { return tau_; }
    const QTable& qTable() const { return q_; }
    const History& history() const { return history_; }
    /// The current observation's sonar scan (all eight units), for drawing.
    const SonarScan& currentScan() const { return scan_; }
    Pose2 robotPose() const;
    double episodeTimeS() const { return episodeTimeS_; }
    /// Box2D work done so far (world steps, ray casts), for benchmarks.
    PhysicsCounters physicsCounters() const;
    /// Scan the rear units too (for drawing; does not change the random sequence).
    void setScanRear(bool on) { scanRear_ = on; }
    /// A noise-free scan of all eight units from any pose in this maze, for drawing a past step
    /// (the timeline). Uses no random numbers and changes nothing.
    SonarScan idealScanAt(const Pose2& pose) const;

  private:
    void beginEpisode();
    void sense();
    ActionProbabilities policyProbabilities(int state, const GroupedDistances& d, double tau) const;
    MotionResult execute(Action action, const std::function<void(const Pose2&)>& onSubstep);

    Maze maze_;
    SimulationParams params_;
    SimulationParams activeParams_;  ///< what the current learning run was started with
    StateEncoder encoder_;
    SonarModel sonar_;
    Rng rng_;
    QTable q_;
    double tau_ = 0.0;
    History history_;
    std::unique_ptr<PhysicsWorld> world_;
    PhysicsCounters retiredCounters_;  ///< Box2D work of earlier episodes' worlds
    SonarScan scan_;
    GroupedDistances observation_;
    int state_ = 0;
    bool episodeRunning_ = false;
    int episodeNumber_ = 0;
    int stepInEpisode_ = 0;
    double episodeTimeS_ = 0.0;
    bool lastWasProtection_ = false;
    bool hasPendingAction_ = false;  ///< SARSA: the next action, drawn when bootstrapping
    Action pendingAction_ = Action::Left;
    bool scanRear_ = false;
};

}  // namespace qnav
