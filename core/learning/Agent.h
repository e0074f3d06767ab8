#pragma once
// The learning robot of the paper, without a body: it sees three distances (left, right, front in
// mm), turns them into a state, decides (the protective backward move, or a choice drawn from its
// policy) and learns from the next observation (health or sub-health reward, temporal-difference
// update, temperature decay): docs/algorithm.md, steps 2-5 and 7-10. It knows nothing of Box2D,
// sonar rays or mazes; core/runner feeds it the environment's observations (core/environment).

#include "core/common/GroupedDistances.h"
#include "core/common/ParamDefaults.h"
#include "core/common/Rng.h"
#include "core/learning/ActionPolicy.h"
#include "core/learning/EligibilityTraces.h"
#include "core/learning/LinearFeatures.h"
#include "core/learning/NeuralQ.h"
#include "core/learning/QTable.h"
#include "core/learning/RewardTables.h"
#include "core/learning/StateEncoder.h"
#include "core/learning/TemporalDifference.h"

namespace qnav {

/// Everything the agent is configured with. encoding, farMm, tau0, the learner, its trace kind and
/// its features belong to a learning run: they act from the next reset() only (the state count,
/// tau's start and what the values mean cannot change midway). lambda acts from the next episode
/// (an episode's traces decay by the beta * lambda it began with).
struct AgentSettings {
    StateEncoding encoding = StateEncoding::Rank;  ///< the paper's rank state
    double subHealthMm = defaults::kSubHealthMm;   ///< sub-health when any distance is below this
    double farMm = defaults::kFarMm;               ///< binned encoding: mid/far boundary
    PolicySettings policy;
    LearnerKind learner = LearnerKind::QLearning;  ///< the paper's
    double lambda = defaults::kLambda;             ///< trace learners: traces decay by beta*lambda
    TraceKind traces = TraceKind::Replacing;       ///< trace learners: how a visit marks its trace
    LinearFeatureSettings linearFeatures;          ///< linear Q's features
    NeuralQSettings network;                       ///< DQN's network, replay and Adam
    double eta = defaults::kEta;                   ///< learning rate
    double beta = defaults::kBeta;                 ///< discount factor
    double tau0 = defaults::kTau0;                 ///< initial Boltzmann temperature
    double tauDecay = defaults::kTauDecay;  ///< tau <- max(tau_min, tau * tau_decay) after learning
    double tauMin = defaults::kTauMin;      ///< temperature floor; 0 is the paper taken literally
    bool protection = true;                 ///< the protective backward move at all (the paper's)
    double protectMm = defaults::kProtectMm;  ///< back up when any distance is below this
    RewardTables rewards = RewardTables::paper();
};
/// The agent's defaults, made once: a run's parameters start from them.
inline const AgentSettings& defaultAgentSettings() {
    static const AgentSettings settings;
    return settings;
}

/// Where an observation lies by the agent's two distance rules, as the agent sees it: what the
/// GUI lights its rings and words by, never re-derived from readings.
struct ObservationZones {
    bool subHealth = false;  ///< a distance below subHealthMm: rewards from the sub-health table
    bool protectionZone = false;  ///< protection on and a distance below protectMm
};

/// Steps 2-5 for one observation: what the agent saw and what it does.
struct AgentDecision {
    GroupedDistances distances;  ///< the observation decided on
    int state = 0;               ///< its state under the encoding
    int rankState = 0;           ///< its rank state, which indexes the reward tables
    ObservationZones zones;      ///< of `distances`
    /// The protective backward move, not a choice. In the protection zone without it, the guard
    /// (the last move was protective) let the learner choose.
    bool protection = false;
    ActionProbabilities probabilities{};  ///< P(a | s) (zeros on protection)
    Action action = Action::Backward;
    double tau = 0.0;  ///< the temperature of the choice
};

/// Steps 7-10 after the move: what the agent learned.
struct AgentLearning {
    int nextState = 0;
    bool subHealth = false;  ///< any distance after the move below subHealthMm
    double reward = 0.0;     ///< 0 on protection
    bool learned = false;    ///< the values were updated (never on protection or for baselines)
    double qBefore = 0.0;    ///< Q(s, a) before (0 on protection)
    double qAfter = 0.0;     ///< Q(s, a) after (0 on protection)
    double bootstrap = 0.0;  ///< value of s' the target used (0 when terminated)
    double target = 0.0;     ///< r + beta * bootstrap
    /// Trace learners: eta * (target - qBefore), added times its trace to every traced entry.
    /// Linear Q: eta / |phi|^2 * (target - qBefore), added times phi_f to each w(f, a). What the
    /// history replays the update from (StepRecord::update); 0 for the one-value learners.
    double valueStep = 0.0;
    /// Trace learners: what every trace was multiplied by before this step's was marked (the
    /// episode's beta * lambda, or 0: Watkins' cut after an exploratory action).
    double traceDecay = 0.0;
    /// DQN: a minibatch was trained on (the replay ring held a batch), and its mean Huber loss.
    bool trainedBatch = false;
    double batchLoss = 0.0;
};

class Agent {
  public:
    explicit Agent(const AgentSettings& settings);

    /// New settings; encoding, farMm and tau0 wait for reset() (see AgentSettings).
    void setSettings(const AgentSettings& settings);
    /// A new learning run: every setting applies, Q-table zero, tau = tau0.
    void reset();
    /// The first observation of an episode (the Q-table and tau carry on across episodes).
    void startEpisode(const GroupedDistances& first);

    /// Steps 2-5 for the current observation. Draws one random number unless protecting (or
    /// SARSA or SARSA(lambda) already drew the action while bootstrapping).
    AgentDecision decide(Rng& rng);
    /// Steps 7-10: reward, update and temperature for `decision` given the observation after the
    /// move. `terminated` (the exit reached) drops the bootstrap. SARSA and SARSA(lambda) draw
    /// their next action here.
    AgentLearning learn(const AgentDecision& decision, const GroupedDistances& next,
                        bool terminated, Rng& rng);

    const StateEncoder& encoder() const { return encoder_; }
    /// The learner of the current learning run (the settings' waits for reset()).
    LearnerKind learner() const { return runSettings_.learner; }
    /// What the run learns: the Q-table (a row per state), or linear Q's weights (a row per
    /// feature, LinearFeatures); empty for DQN, whose values are a network (network()).
    const QTable& qTable() const { return q_; }
    /// Rows of qTable(): the encoding's states, linear Q's features, or none (DQN).
    int valueRows() const;
    /// DQN's network (unused by the other learners).
    const NeuralQ& network() const { return network_; }
    /// Everything the agent has learned, as numbers: the table or the weights, or DQN's whole
    /// state (both networks, Adam's moments, the replay ring). The run's checkpoints keep it.
    std::vector<double> learnedState() const;
    /// Puts back what learnedState() gave; false (nothing changed) when it does not fit.
    bool setLearnedState(const std::vector<double>& state);
    /// Linear Q's features (of the run's settings; unused by the tabular learners).
    const LinearFeatures& linearFeatures() const { return features_; }
    /// beta * lambda as the episode began: what its traces decay by (trace learners).
    double episodeTraceDecay() const { return episodeTraceDecay_; }
    /// The trace learners' traces now (empty for the others).
    const EligibilityTraces& traces() const { return traces_; }
    /// Q(o, a) of the three actions for the observation `d` in state `state`: the table's row,
    /// or linear Q's w_a . phi(d).
    std::array<double, kLearnedActionCount> actionValues(int state,
                                                         const GroupedDistances& d) const;
    /// Replaces the values; they must have valueRows() rows (else std::invalid_argument).
    void setQTable(const QTable& table);
    double tau() const { return tau_; }
    void setTau(double tau) { tau_ = tau; }
    int state() const { return state_; }  ///< the state of the current observation
    /// Steps 4 and 7's distance rules applied to `d`.
    ObservationZones zonesOf(const GroupedDistances& d) const;

  private:
    /// Step 4: back up instead of choosing? Never twice in a row (see decide()).
    bool shouldProtect(const ObservationZones& zones) const;
    ActionProbabilities probabilities(int state, const GroupedDistances& d, double tau) const;
    /// Step 9 for a learned policy; draws SARSA's and SARSA(lambda)'s next action.
    void update(const AgentDecision& decision, const GroupedDistances& next, bool terminated,
                double nextTau, Rng& rng, AgentLearning& learning);
    /// Step 9's change of the values for the TD target, by the run's learner.
    void moveValues(const AgentDecision& decision, AgentLearning& learning);
    /// Step 9 for DQN: the transition into the replay ring, one minibatch trained.
    void trainNetwork(const AgentDecision& decision, const GroupedDistances& next, bool terminated,
                      Rng& rng, AgentLearning& learning);

    AgentSettings settings_;
    AgentSettings runSettings_;  ///< what the current learning run was started with
    StateEncoder encoder_;
    QTable q_;
    EligibilityTraces traces_;
    LinearFeatures features_;
    NeuralQ network_;
    mutable std::vector<double>
        phi_;                         ///< linear Q: a feature buffer, so deciding allocates nothing
    double episodeTraceDecay_ = 0.0;  ///< beta * lambda as the episode began
    double tau_ = 0.0;
    GroupedDistances observation_;
    int state_ = 0;
    bool lastWasProtection_ = false;
    bool hasPendingAction_ = false;  ///< SARSA: the next action, drawn when bootstrapping
    Action pendingAction_ = Action::Left;
};

}  // namespace qnav
