#pragma once
// Linear Q: Q(o, a) = w_a . phi(o), over features of the three grouped distances instead of a
// table of states. Each distance is covered by Gaussian radial basis functions with evenly spaced
// centres from 0 to maxMm (each as wide as the spacing, so neighbouring ones overlap and the value
// varies smoothly with the distance); a bias feature is always 1; optionally a one-hot of the
// paper's rank state adds what the rank tells (which distance is largest), which no sum of
// per-distance features can. The weights are kept as a table of feature rows, row f holding
// w(f, L), w(f, R), w(f, F) (qTableIndex(f, a)), so the history, the files and the Q-table dock
// hold them as they hold a Q-table.
//
// The update is semi-gradient Q-learning with a normalised step (NLMS):
//   w_a <- w_a + eta / |phi|^2 * delta * phi,   delta = r + beta max_a' Q(o', a') - Q(o, a)
// so eta means what it means for the table: the share of the TD error the value at o moves by
// (with one-hot features it is the tabular rule). The agent and the history's replay
// (core/runner/QTableCursor.h) run the same code, so the weights rebuilt from the history are the
// agent's to the bit.

#include "core/common/Action.h"
#include "core/common/GroupedDistances.h"
#include "core/common/ParamDefaults.h"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace qnav {

struct LinearFeatureSettings {
    int centresPerDistance = defaults::kRbfCentres;  ///< radial functions on left, right, front
    double maxMm = defaults::kRbfMaxMm;  ///< the last centre; distances beyond it count as this far
    bool rankFeatures = true;            ///< add a one-hot of the rank state (6 features)
    bool operator==(const LinearFeatureSettings&) const = default;
};

class LinearFeatures {
  public:
    explicit LinearFeatures(const LinearFeatureSettings& settings = {});

    const LinearFeatureSettings& settings() const { return settings_; }
    /// Features per observation: 3 x centres, the bias, and 6 rank features when on.
    int count() const { return count_; }
    /// phi(d) into `out` (count() values).
    void compute(const GroupedDistances& d, std::span<double> out) const;
    /// What feature `f` responds to, for a student: "left near 400 mm", "bias", "rank [1 2 3]".
    std::string name(int f) const { return describe(f, false); }
    /// The same as a file's column or key: "left_400mm", "bias", "rank_123".
    std::string key(int f) const { return describe(f, true); }
    /// The distance (0 left, 1 right, 2 front) and centre (mm) of a radial feature; false for the
    /// bias and the rank features.
    bool radialFeature(int f, int& distance, double& centreMm) const;

  private:
    std::string describe(int f, bool asKey) const;

    LinearFeatureSettings settings_;
    int count_ = 0;
    double spacingMm_ = 0.0;
};

/// Q(o, a) for the three actions from the weights (feature rows) and phi(o).
std::array<double, kLearnedActionCount> linearActionValues(std::span<const double> weights,
                                                           std::span<const double> phi);
/// eta / |phi|^2: the step per unit TD error (0 when phi is all zero).
double normalisedStepSize(double eta, std::span<const double> phi);
/// w(f, a) += step * phi_f for every feature f with phi_f != 0.
void addLinearStep(std::span<double> weights, std::span<const double> phi, int action, double step);

}  // namespace qnav
