#include "core/learning/NeuralQ.h"

#include "core/learning/StateEncoder.h"

#include <algorithm>
#include <cmath>

namespace qnav {

namespace {
constexpr double kAdamBeta1 = 0.9, kAdamBeta2 = 0.999, kAdamEpsilon = 1e-8;
constexpr double kHuberDelta = 1.0;
constexpr std::size_t kStateHeader = 4;  // initialised, training steps, ring next, ring size
constexpr std::size_t kTransitionNumbers = 9;

double huber(double d) {
    const double a = std::abs(d);
    return a <= kHuberDelta ? 0.5 * d * d : kHuberDelta * (a - 0.5 * kHuberDelta);
}
double huberSlope(double d) {
    return std::clamp(d, -kHuberDelta, kHuberDelta);
}

/// Visits every parameter of a network, layer by layer, weights (column-major) then bias.
template <typename Network, typename Visit>
void forEachParameter(Network& net, Visit visit) {
    for (auto& layer : net) {
        for (Eigen::Index i = 0; i < layer.weights.size(); ++i)
            visit(layer.weights.data()[i]);
        for (Eigen::Index i = 0; i < layer.bias.size(); ++i)
            visit(layer.bias.data()[i]);
    }
}
}  // namespace

NeuralQ::NeuralQ(const NeuralQSettings& settings) : settings_(settings) {
    std::vector<int> sizes{kInputs};
    for (int l = 0; l < settings_.hiddenLayers; ++l)
        sizes.push_back(settings_.hiddenWidth);
    sizes.push_back(kLearnedActionCount);
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
        online_.push_back(
            {Eigen::MatrixXd::Zero(sizes[l + 1], sizes[l]), Eigen::VectorXd::Zero(sizes[l + 1])});
    target_ = firstMoment_ = secondMoment_ = online_;
    replay_.reserve(static_cast<std::size_t>(std::max(settings_.replayCapacity, 1)));
}

void NeuralQ::setRuntimeSettings(const NeuralQSettings& settings) {
    settings_.learningRate = settings.learningRate;
    settings_.batchSize = settings.batchSize;
    settings_.targetSyncSteps = settings.targetSyncSteps;
}

void NeuralQ::initialise(Rng& rng) {
    // He-uniform: each weight uniform in +-sqrt(6 / inputs of its layer), in a fixed order.
    for (Layer& layer : online_) {
        const double limit = std::sqrt(6.0 / static_cast<double>(layer.weights.cols()));
        for (Eigen::Index i = 0; i < layer.weights.size(); ++i)
            layer.weights.data()[i] = (2.0 * rng.uniform01() - 1.0) * limit;
        layer.bias.setZero();
    }
    target_ = online_;
    initialised_ = true;
}

Eigen::MatrixXd NeuralQ::inputsOf(const std::vector<const GroupedDistances*>& observations) {
    Eigen::MatrixXd x =
        Eigen::MatrixXd::Zero(kInputs, static_cast<Eigen::Index>(observations.size()));
    for (std::size_t i = 0; i < observations.size(); ++i) {
        const GroupedDistances& d = *observations[i];
        const auto column = static_cast<Eigen::Index>(i);
        x(0, column) = std::min(d.leftMm, kInputScaleMm) / kInputScaleMm;
        x(1, column) = std::min(d.rightMm, kInputScaleMm) / kInputScaleMm;
        x(2, column) = std::min(d.frontMm, kInputScaleMm) / kInputScaleMm;
        x(3 + rankStateIndex(d), column) = 1.0;
    }
    return x;
}

std::vector<Eigen::MatrixXd> NeuralQ::forward(const Network& net, const Eigen::MatrixXd& inputs) {
    std::vector<Eigen::MatrixXd> activations{inputs};
    for (std::size_t l = 0; l < net.size(); ++l) {
        Eigen::MatrixXd z = net[l].weights * activations.back();
        z.colwise() += net[l].bias;
        if (l + 1 < net.size())
            z = z.cwiseMax(0.0);  // ReLU
        activations.push_back(std::move(z));
    }
    return activations;
}

std::array<double, kLearnedActionCount> NeuralQ::values(const GroupedDistances& d) const {
    if (!initialised_)
        return {};
    const Eigen::MatrixXd q = forward(online_, inputsOf({&d})).back();
    return {q(0, 0), q(1, 0), q(2, 0)};
}

double NeuralQ::lossAndGradient(const std::vector<const Transition*>& batch,
                                const std::vector<double>& targets, Network* gradient) const {
    std::vector<const GroupedDistances*> observations;
    for (const Transition* t : batch)
        observations.push_back(&t->observation);
    const std::vector<Eigen::MatrixXd> activations = forward(online_, inputsOf(observations));
    const Eigen::MatrixXd& q = activations.back();
    const auto count = static_cast<double>(batch.size());
    Eigen::MatrixXd slope = Eigen::MatrixXd::Zero(q.rows(), q.cols());
    double loss = 0.0;
    for (std::size_t i = 0; i < batch.size(); ++i) {
        const auto column = static_cast<Eigen::Index>(i);
        const double error = q(batch[i]->action, column) - targets[i];
        loss += huber(error);
        slope(batch[i]->action, column) = huberSlope(error) / count;
    }
    if (gradient) {
        *gradient = online_;
        for (std::size_t l = online_.size(); l-- > 0;) {
            (*gradient)[l].weights = slope * activations[l].transpose();
            (*gradient)[l].bias = slope.rowwise().sum();
            if (l > 0) {
                const Eigen::MatrixXd back = online_[l].weights.transpose() * slope;
                slope = back.cwiseProduct((activations[l].array() > 0.0).cast<double>().matrix());
            }
        }
    }
    return loss / count;
}

void NeuralQ::adamStep(const Network& gradient) {
    adamSteps_ += 1.0;
    const double correction1 = 1.0 - std::pow(kAdamBeta1, adamSteps_);
    const double correction2 = 1.0 - std::pow(kAdamBeta2, adamSteps_);
    for (std::size_t l = 0; l < online_.size(); ++l) {
        const auto step = [&](auto& parameter, auto& m, auto& v, const auto& g) {
            m = kAdamBeta1 * m + (1.0 - kAdamBeta1) * g;
            v = kAdamBeta2 * v + (1.0 - kAdamBeta2) * g.cwiseProduct(g);
            parameter -= (settings_.learningRate * (m / correction1).array() /
                          ((v / correction2).array().sqrt() + kAdamEpsilon))
                             .matrix();
        };
        step(online_[l].weights, firstMoment_[l].weights, secondMoment_[l].weights,
             gradient[l].weights);
        step(online_[l].bias, firstMoment_[l].bias, secondMoment_[l].bias, gradient[l].bias);
    }
}

NeuralQ::TrainResult NeuralQ::learn(const Transition& t, double beta, Rng& rng) {
    if (!initialised_)
        initialise(rng);
    const auto capacity = static_cast<std::size_t>(std::max(settings_.replayCapacity, 1));
    if (replay_.size() < capacity)
        replay_.push_back(t);
    else
        replay_[replayNext_] = t;
    replayNext_ = (replayNext_ + 1) % capacity;

    TrainResult result;
    if (!t.terminated) {
        const Eigen::MatrixXd next = forward(target_, inputsOf({&t.next})).back();
        result.bootstrap = next.col(0).maxCoeff();
    }
    const auto batchSize = static_cast<std::size_t>(std::max(settings_.batchSize, 1));
    if (replay_.size() < batchSize)
        return result;
    std::vector<const Transition*> batch;
    std::vector<const GroupedDistances*> nexts;
    for (std::size_t i = 0; i < batchSize; ++i) {
        batch.push_back(&replay_[rng.uniformIndex(replay_.size())]);
        nexts.push_back(&batch.back()->next);
    }
    const Eigen::MatrixXd nextValues = forward(target_, inputsOf(nexts)).back();
    std::vector<double> targets(batchSize);
    for (std::size_t i = 0; i < batchSize; ++i)
        targets[i] =
            batch[i]->reward +
            (batch[i]->terminated ? 0.0
                                  : beta * nextValues.col(static_cast<Eigen::Index>(i)).maxCoeff());
    Network gradient;
    result.loss = lossAndGradient(batch, targets, &gradient);
    adamStep(gradient);
    result.trained = true;
    // adamSteps_ counts the training steps (one Adam step each).
    if (std::fmod(adamSteps_, static_cast<double>(std::max(settings_.targetSyncSteps, 1))) == 0.0)
        target_ = online_;
    return result;
}

std::size_t NeuralQ::parameterCount() const {
    std::size_t count = 0;
    for (const Layer& layer : online_)
        count += static_cast<std::size_t>(layer.weights.size() + layer.bias.size());
    return count;
}

std::vector<double> NeuralQ::parameters() const {
    std::vector<double> out;
    forEachParameter(online_, [&](const double& v) { out.push_back(v); });
    return out;
}

void NeuralQ::setParameters(const std::vector<double>& parameters) {
    std::size_t i = 0;
    forEachParameter(online_, [&](double& v) { v = parameters[i++]; });
}

double NeuralQ::batchLoss(const std::vector<Transition>& batch,
                          const std::vector<double>& targets) const {
    std::vector<const Transition*> pointers;
    for (const Transition& t : batch)
        pointers.push_back(&t);
    return lossAndGradient(pointers, targets, nullptr);
}

std::vector<double> NeuralQ::batchGradient(const std::vector<Transition>& batch,
                                           const std::vector<double>& targets) const {
    std::vector<const Transition*> pointers;
    for (const Transition& t : batch)
        pointers.push_back(&t);
    Network gradient;
    lossAndGradient(pointers, targets, &gradient);
    std::vector<double> out;
    forEachParameter(gradient, [&](const double& v) { out.push_back(v); });
    return out;
}

std::vector<double> NeuralQ::state() const {
    std::vector<double> out{initialised_ ? 1.0 : 0.0, adamSteps_, static_cast<double>(replayNext_),
                            static_cast<double>(replay_.size())};
    for (const Network* net : {&online_, &target_, &firstMoment_, &secondMoment_})
        forEachParameter(*net, [&](const double& v) { out.push_back(v); });
    for (const Transition& t : replay_)
        out.insert(out.end(), {t.observation.leftMm, t.observation.rightMm, t.observation.frontMm,
                               static_cast<double>(t.action), t.reward, t.next.leftMm,
                               t.next.rightMm, t.next.frontMm, t.terminated ? 1.0 : 0.0});
    return out;
}

bool NeuralQ::setState(const std::vector<double>& state) {
    const std::size_t parameters = 4 * parameterCount();
    if (state.size() < kStateHeader + parameters)
        return false;
    const double ring = state[3];
    const auto capacity = static_cast<double>(std::max(settings_.replayCapacity, 1));
    if (!(ring >= 0 && ring <= capacity && ring == std::floor(ring)) ||
        state.size() !=
            kStateHeader + parameters + static_cast<std::size_t>(ring) * kTransitionNumbers ||
        !(state[2] >= 0 && state[2] < capacity && state[2] == std::floor(state[2])))
        return false;
    initialised_ = state[0] != 0.0;
    adamSteps_ = state[1];
    replayNext_ = static_cast<std::size_t>(state[2]);
    std::size_t i = kStateHeader;
    for (Network* net : {&online_, &target_, &firstMoment_, &secondMoment_})
        forEachParameter(*net, [&](double& v) { v = state[i++]; });
    replay_.clear();
    for (std::size_t k = 0; k < static_cast<std::size_t>(ring); ++k, i += kTransitionNumbers) {
        Transition t;
        t.observation = {state[i], state[i + 1], state[i + 2]};
        t.action = std::clamp(static_cast<int>(state[i + 3]), 0, kLearnedActionCount - 1);
        t.reward = state[i + 4];
        t.next = {state[i + 5], state[i + 6], state[i + 7]};
        t.terminated = state[i + 8] != 0.0;
        replay_.push_back(t);
    }
    return true;
}

}  // namespace qnav
