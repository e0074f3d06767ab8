#pragma once
// A small neural-network Q (DQN) in Eigen: a multilayer perceptron from the three grouped
// distances (scaled to [0, 1]) and a one-hot of the rank state to Q(o, L), Q(o, R), Q(o, F);
// ReLU hidden layers; experience replay (a ring of the last transitions, a minibatch drawn
// uniformly each learning step); a target network copied from the online one every so many
// training steps; Adam on the Huber loss of the TD error. No machine-learning framework: every
// random draw (the weights' initialisation, the minibatches) comes from the run's generator and
// every sum has a fixed order, so the same seed gives the same bytes on any thread count.
//
// The whole learner (both networks, Adam's moments, the replay ring) is one vector of numbers
// (state(), setState()), which the run's checkpoints keep, so a run restored from a checkpoint
// goes on exactly as it went.

#include "core/common/Action.h"
#include "core/common/GroupedDistances.h"
#include "core/common/Rng.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace qnav {

struct NeuralQSettings {
    int hiddenWidth = 32;        ///< units per hidden layer
    int hiddenLayers = 2;        ///< hidden layers
    double learningRate = 0.01;  ///< Adam's step size (0.001 learns too slowly here)
    int batchSize = 32;          ///< transitions per training step
    int replayCapacity = 2000;   ///< transitions the replay ring keeps
    int targetSyncSteps = 100;   ///< training steps between copies to the target network
    bool operator==(const NeuralQSettings&) const = default;
};

/// One transition of the replay ring, kept as the distances it saw (the inputs are made again).
struct Transition {
    GroupedDistances observation;
    int action = 0;
    double reward = 0.0;
    GroupedDistances next;
    bool terminated = false;
};

class NeuralQ {
  public:
    /// Inputs: left, right, front scaled by this, clipped to 1, then the rank one-hot.
    static constexpr double kInputScaleMm = 2000.0;
    static constexpr int kInputs = 3 + 6;

    explicit NeuralQ(const NeuralQSettings& settings = {});

    const NeuralQSettings& settings() const { return settings_; }
    /// Runtime settings (learning rate, batch, target sync) may change; the shape and the
    /// replay capacity are the run's.
    void setRuntimeSettings(const NeuralQSettings& settings);

    /// The weights are drawn (He-uniform, biases zero) from `rng` the first time the network is
    /// used in a run, so that the draws come from the run's generator.
    bool initialised() const { return initialised_; }
    void initialise(Rng& rng);

    /// Q(o, a) of the online network (zeros before initialisation).
    std::array<double, kLearnedActionCount> values(const GroupedDistances& d) const;

    struct TrainResult {
        bool trained = false;    ///< false while the ring holds fewer than a batch
        double loss = 0.0;       ///< mean Huber loss of the batch before the step
        double bootstrap = 0.0;  ///< max_a' Q_target(o', a') of the new transition (0 terminated)
    };
    /// Adds `t` to the ring, then one Adam step on a minibatch drawn from it with `rng`, the
    /// targets r + beta max_a' Q_target(o', a') (r alone when terminated).
    TrainResult learn(const Transition& t, double beta, Rng& rng);

    /// Everything, as one vector of numbers (checkpoints), and back; false (unchanged) when the
    /// vector does not fit these settings.
    std::vector<double> state() const;
    bool setState(const std::vector<double>& state);

    // For the gradient check: the online parameters in one vector, the mean Huber loss of a
    // batch and its gradient with respect to them (the same order).
    std::vector<double> parameters() const;
    void setParameters(const std::vector<double>& parameters);
    double batchLoss(const std::vector<Transition>& batch,
                     const std::vector<double>& targets) const;
    std::vector<double> batchGradient(const std::vector<Transition>& batch,
                                      const std::vector<double>& targets) const;
    /// Parameters of the online network.
    std::size_t parameterCount() const;
    std::size_t replaySize() const { return replay_.size(); }

  private:
    struct Layer {
        Eigen::MatrixXd weights;  ///< out x in
        Eigen::VectorXd bias;
    };
    using Network = std::vector<Layer>;

    static Eigen::MatrixXd inputsOf(const std::vector<const GroupedDistances*>& observations);
    /// The activations of every layer for the columns of `inputs` (the last is Q).
    static std::vector<Eigen::MatrixXd> forward(const Network& net, const Eigen::MatrixXd& inputs);
    /// Mean Huber loss and its gradient (a network of the same shape) for the batch.
    double lossAndGradient(const std::vector<const Transition*>& batch,
                           const std::vector<double>& targets, Network* gradient) const;
    void adamStep(const Network& gradient);

    NeuralQSettings settings_;
    bool initialised_ = false;
    Network online_, target_, firstMoment_, secondMoment_;
    double adamSteps_ = 0.0;  ///< Adam's steps so far: one a training step
    std::vector<Transition> replay_;
    std::size_t replayNext_ = 0;
};

}  // namespace qnav
