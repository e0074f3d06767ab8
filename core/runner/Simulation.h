#pragma once
// The episode runner of docs/algorithm.md. It composes the environment (core/environment:
// maze, physics, sonar; knows nothing of learning) and the agent (core/learning/Agent.h: states,
// rewards, policy, update; knows nothing of Box2D) and records what they do: per decision step
// the agent decides on the environment's observation (steps 2-5), the environment executes the
// action and senses again (steps 6-7), the agent learns from that (steps 7-10), and the step goes
// into the history. It owns one run: the parameters, the run's one random generator (shared by
// the sonar noise and the agent's draws, in that order), the environment, the agent and the
// history. It also keeps the run's journal (core/runner/RunJournal.h), its inputs plus
// checkpoints, from which the same run can be restored and re-created step by step.
//
// A run's first episode begins with the run (at construction and at every resetLearning()): the
// robot senses at its start pose at once, so that what is shown before the first step is that
// reading, never an old one. The random sequence is the same as sensing at the first step.

#include "core/environment/NavigationEnv.h"
#include "core/learning/Agent.h"
#include "core/maze/Maze.h"
#include "core/params/SimulationParams.h"
#include "core/runner/History.h"
#include "core/runner/RunJournal.h"
#include "core/runner/StepRecreator.h"

#include <filesystem>
#include <functional>
#include <memory>

namespace qnav {

/// One value a many-value update changed (trace learners, linear Q), for "This step".
struct ValueChange {
    int row = 0;  ///< the state (trace learners) or the feature (linear Q)
    Action action = Action::Left;
    double weight = 0.0;  ///< its trace e, or the feature's value phi_f at the observation
    double before = 0.0;
    double after = 0.0;
};

/// Everything about the last decision, for the GUI's "This step" panel and for tests.
struct DecisionDetail {
    StepRecord record;
    ActionProbabilities probabilities{};  ///< P(a | s) under the policy (zeros on protection)
    double qBefore = 0.0;
    double qAfter = 0.0;      ///< Q(s, a) after the update
    double valueStep = 0.0;   ///< AgentLearning::valueStep (trace learners and linear Q)
    double traceDecay = 0.0;  ///< AgentLearning::traceDecay (trace learners)
    LearnerKind learner = LearnerKind::QLearning;  ///< the run's
    bool trainedBatch = false;                     ///< DQN: a minibatch was trained on
    double batchLoss = 0.0;                        ///< DQN: its mean Huber loss before the step
    /// Trace learners and linear Q: every value the update changed, in the order it moved them
    /// (traces in the order marked; features in row order).
    std::vector<ValueChange> changes;
    double bootstrap = 0.0;   ///< value of s' the target used (0 when terminated)
    double target = 0.0;      ///< r + beta * bootstrap
    int rankState = 0;        ///< rank part of the state (rewards are indexed by it)
    bool terminated = false;  ///< reached the exit
    bool truncated = false;   ///< reached max_steps
};

/// The agent's and the environment's settings taken from the run's parameters.
AgentSettings agentSettingsOf(const SimulationParams& params);
EnvironmentSettings environmentSettingsOf(const SimulationParams& params);
/// How the history of a run of these parameters rebuilds its values (History::valueReplayRule).
ValueReplayRule valueReplayRuleOf(const SimulationParams& params);

class Simulation {
  public:
    Simulation(Maze maze, SimulationParams params);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    const Maze& maze() const { return env_.maze(); }
    const SimulationParams& params() const { return params_; }
    const StateEncoder& encoder() const { return agent_.encoder(); }
    const NavigationEnv& environment() const { return env_; }
    const Agent& agent() const { return agent_; }

    /// Changes parameters that take effect at once (rates, distances, rewards, policy...).
    /// Those that only a fresh learning run reads (seed, encoding, tau0, ...) are stored but act
    /// only from the next resetLearning(), and the physics settings from the next episode; each
    /// key's ParamSpec::timing in core/config/ParamRegistry.h says which.
    void updateParams(const SimulationParams& params);
    /// The parameters the current learning run was started with (at the last resetLearning()).
    const SimulationParams& learningRunParams() const { return learningRunParams_; }
    /// The parameters the current (or last) episode began with: its physics world's.
    const SimulationParams& episodeParams() const { return episodeParams_; }

    /// Fresh start: zero Q-table, tau = tau0, generator reseeded, history cleared; the first
    /// episode begins (the robot senses at its start pose).
    void resetLearning();
    /// Abandons the current episode (if any) and starts the next one on a fresh physics world,
    /// keeping the Q-table and tau. An episode with no step yet is begun again in its place.
    void restartEpisode();
    /// Begins the next episode now, as the next step() would (nothing when one is running):
    /// the robot senses at its start pose, so a caller can show it before the first decision.
    /// Unlike restartEpisode() it adds no input to the journal while the next thing is a step,
    /// since a step would begin the episode the same way: a run that goes from episode to
    /// episode keeps a journal that does not grow with its episodes. An input that comes first
    /// is recorded after the restart it then needs (see record()).
    void beginNextEpisode();
    /// Replaces the Q-table (e.g. imported); must have the encoding's state count.
    void setQTable(const QTable& table);
    /// Replaces the Boltzmann temperature (e.g. carried over to a rebuilt simulation).
    void setTau(double tau);

    /// The run's inputs and checkpoints so far (see core/runner/RunJournal.h).
    const RunJournal& journal() const { return journal_; }
    /// Steps made in this learning run: the history's, plus those before it when the history
    /// was restored without them (a replay from a checkpoint).
    std::size_t stepIndex() const { return stepsBefore_ + history_.size(); }
    /// The run of `journal` on `maze` as it was where its checkpoint `checkpoint` began an
    /// episode: that episode begun, `before` as the history up to there (the steps before the
    /// checkpoint, or none at all for a replay that needs only what comes after). Throws
    /// std::invalid_argument when the checkpoint does not fit (its Q-table, its generator state,
    /// `before` longer than it).
    static std::unique_ptr<Simulation> restore(Maze maze, const RunJournal& journal,
                                               std::size_t checkpoint, History before = {});
    /// What a replay shows of each step: its decision, and the scan it was decided on.
    using ReplayObserver =
        std::function<void(const DecisionDetail& detail, const SonarScan& scanBefore)>;
    /// Goes on as `source` went after this simulation's state (restored from one of its
    /// checkpoints): applies its inputs in order and steps until stepIndex() is `untilStep`, with
    /// the inputs that came at that step applied too. False when `source` does not follow from
    /// here (an input before the current step).
    bool replayInputs(const RunJournal& source, std::size_t untilStep,
                      const ReplayObserver& onStep = {});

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
    int episodeNumber() const { return episodeNumber_; }  ///< 1-based
    int stepInEpisode() const { return env_.stepCount(); }
    double tau() const { return agent_.tau(); }
    const QTable& qTable() const { return agent_.qTable(); }
    const History& history() const { return history_; }
    /// History::releaseStepsBefore of this run's history (a caller that streamed the steps out).
    void releaseStepsBefore(std::size_t index) { history_.releaseStepsBefore(index); }
    /// History::keepResidentWithin, the stores' files made in `directory`, each holding at most
    /// `storeBytes`. Throws std::runtime_error naming the directory when it cannot (the history
    /// stays on the heap).
    void keepHistoryResidentWithin(
        std::size_t residentBytes, const std::filesystem::path& directory,
        std::size_t storeBytes = MappedChunkStore::kDefaultCapacityBytes) {
        history_.keepResidentWithin(residentBytes, directory, storeBytes);
    }
    /// Steps of this run's history made again from its journal (those the history let go).
    const StepRecreator& stepRecreator() const { return *recreator_; }
    /// History::evictOldRecords.
    void evictOldHistory() { history_.evictOldRecords(); }
    /// The current observation's sonar scan (all eight units), for drawing.
    const SonarScan& currentScan() const { return env_.observation().scan; }
    /// The state the learner is in now: its encoding of the current observation.
    int currentState() const { return encoder().encode(env_.observation().distances); }
    /// The agent's distance rules for the current observation (the next decision's).
    ObservationZones currentZones() const { return agent_.zonesOf(env_.observation().distances); }
    Pose2 robotPose() const { return env_.robotPose(); }
    /// Box2D work done so far (world steps, ray casts), for benchmarks.
    PhysicsCounters physicsCounters() const { return env_.physicsCounters(); }
    /// Scan the rear units too (for drawing; does not change the random sequence).
    void setScanRear(bool on) { env_.setScanRear(on); }
    /// A noise-free scan of all eight units from any pose in this maze, for drawing a past step
    /// (the timeline). Uses no random numbers and changes nothing.
    SonarScan idealScanAt(const Pose2& pose) const { return env_.idealScanAt(pose); }

  private:
    struct RestoreTag {};
    /// The run's simulation before anything is begun (restore() takes it from there).
    Simulation(Maze maze, const SimulationParams& learningRun, RestoreTag);
    void beginEpisode();
    /// Lets the history read the steps it let go by making them again (History::setStepRefill).
    void connectStepRefill();
    /// The checkpoint of an episode about to begin, when one is due.
    void checkpointIfDue();
    void record(RunInput input);
    void applyParams(const SimulationParams& params);
    void doRestartEpisode();
    void doSetQTable(const QTable& table);
    /// The decision's context as the history keeps it: pose, clock, readings, state, tau.
    StepRecord recordBefore(const AgentDecision& decision) const;
    void recordAfter(const AgentDecision& decision, const EnvironmentStep& outcome,
                     const AgentLearning& learning, StepRecord& record);
    /// The values the last update changed from `before` (DecisionDetail::changes).
    std::vector<ValueChange> changedValues(const AgentDecision& decision,
                                           const std::vector<double>& before) const;

    SimulationParams params_;
    SimulationParams learningRunParams_;  ///< what the current learning run was started with
    SimulationParams episodeParams_;      ///< what the current episode began with
    Rng rng_;                             ///< the run's one generator; declared before its users
    NavigationEnv env_;
    Agent agent_;
    History history_;
    RunJournal journal_;
    std::unique_ptr<StepRecreator> recreator_;  ///< makes the steps history_ let go again
    std::size_t stepsBefore_ = 0;               ///< steps of the run before history_'s first
    bool episodeRunning_ = false;
    /// A Q-table was put in since the last step: the next episode's starting table must be kept
    /// (History::beginEpisode).
    bool tableFed_ = false;
    /// beginNextEpisode() began the running episode and no step has been made since: an input
    /// now must be preceded in the journal by the restart that began it.
    bool unrecordedBegin_ = false;
    int episodeNumber_ = 0;
};

}  // namespace qnav
