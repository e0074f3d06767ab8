#include "core/learning/LinearFeatures.h"

#include "core/learning/QTable.h"
#include "core/learning/StateEncoder.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qnav {

namespace {
constexpr int kRankStates = kRankStateCount;
const std::array<std::string, 3> kDistanceNames{"left", "right", "front"};
}  // namespace

LinearFeatures::LinearFeatures(const LinearFeatureSettings& settings) : settings_(settings) {
    if (settings_.centresPerDistance < 2 || !(settings_.maxMm > 0.0))
        throw std::invalid_argument("linear features need two centres or more over a range > 0");
    spacingMm_ = settings_.maxMm / (settings_.centresPerDistance - 1);
    count_ = 3 * settings_.centresPerDistance + 1 + (settings_.rankFeatures ? kRankStates : 0);
}

void LinearFeatures::compute(const GroupedDistances& d, std::span<double> out) const {
    const std::array<double, 3> distances{d.leftMm, d.rightMm, d.frontMm};
    std::size_t f = 0;
    for (double mm : distances) {
        const double x = std::clamp(mm, 0.0, settings_.maxMm);
        for (int c = 0; c < settings_.centresPerDistance; ++c) {
            const double z = (x - c * spacingMm_) / spacingMm_;
            out[f++] = std::exp(-0.5 * z * z);
        }
    }
    out[f++] = 1.0;  // bias
    if (settings_.rankFeatures) {
        const int rank = rankStateIndex(d);
        for (int s = 0; s < kRankStates; ++s)
            out[f++] = s == rank ? 1.0 : 0.0;
    }
}

bool LinearFeatures::radialFeature(int f, int& distance, double& centreMm) const {
    if (f < 0 || f >= 3 * settings_.centresPerDistance)
        return false;
    distance = f / settings_.centresPerDistance;
    centreMm = (f % settings_.centresPerDistance) * spacingMm_;
    return true;
}

std::string LinearFeatures::describe(int f, bool asKey) const {
    int distance = 0;
    double centreMm = 0.0;
    if (radialFeature(f, distance, centreMm)) {
        const std::string mm = std::to_string(static_cast<long>(std::lround(centreMm)));
        return kDistanceNames[static_cast<std::size_t>(distance)] +
               (asKey ? "_" + mm + "mm" : " near " + mm + " mm");
    }
    const int bias = 3 * settings_.centresPerDistance;
    if (f == bias)
        return "bias";
    const std::string_view rank = kRankStateLabels[static_cast<std::size_t>(f - bias - 1)];
    return asKey ? "rank_" + std::string(rank) : "rank " + stateVectorText(rank);
}

// The sums run feature by feature in a fixed order, each row a fixed-size Eigen vector (whose
// arithmetic is element by element): the agent and the replay hold their weights at different
// addresses, and a vectorised reduction over a whole mapped matrix may split its sum differently
// by alignment, which would part their bits.
std::array<double, kLearnedActionCount> linearActionValues(std::span<const double> weights,
                                                           std::span<const double> phi) {
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (std::size_t f = 0; f < phi.size(); ++f)
        q += phi[f] *
             Eigen::Map<const Eigen::Vector3d>(&weights[qTableIndex(static_cast<int>(f), 0)]);
    return {q[0], q[1], q[2]};
}

double normalisedStepSize(double eta, std::span<const double> phi) {
    double squared = 0.0;
    for (double v : phi)
        squared += v * v;
    return squared > 0.0 ? eta / squared : 0.0;
}

void addLinearStep(std::span<double> weights, std::span<const double> phi, int action,
                   double step) {
    for (std::size_t f = 0; f < phi.size(); ++f)
        if (phi[f] != 0.0)
            weights[qTableIndex(static_cast<int>(f), action)] += step * phi[f];
}

}  // namespace qnav
