// Linear Q's features and its update, on numbers worked out here.
#include "core/learning/LinearFeatures.h"

#include "core/learning/QTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace qnav {
namespace {

TEST(LinearFeatures, RadialFeaturesCoverEachDistanceThenBiasThenRank) {
    const LinearFeatures features({.centresPerDistance = 5, .maxMm = 2000.0, .rankFeatures = true});
    ASSERT_EQ(features.count(), 3 * 5 + 1 + 6);
    std::vector<double> phi(static_cast<std::size_t>(features.count()));
    features.compute({500.0, 3000.0, 1250.0}, phi);  // left on its centre, right beyond the range
    EXPECT_EQ(phi[1], 1.0);                          // left near 500 mm
    EXPECT_DOUBLE_EQ(phi[0], std::exp(-0.5));        // one spacing away
    EXPECT_EQ(phi[5 + 4], 1.0);                      // right counts as 2000 mm
    EXPECT_DOUBLE_EQ(phi[10 + 2], std::exp(-0.5 * 0.5 * 0.5));  // front 250 mm past 1000
    EXPECT_EQ(phi[15], 1.0);                                    // bias
    // [left right front] ranks [1 3 2]: state "132", row 1 of the rank states.
    for (int s = 0; s < 6; ++s)
        EXPECT_EQ(phi[static_cast<std::size_t>(16 + s)], s == 1 ? 1.0 : 0.0);
    EXPECT_EQ(features.name(1), "left near 500 mm");
    EXPECT_EQ(features.key(14), "front_2000mm");
    EXPECT_EQ(features.name(15), "bias");
    EXPECT_EQ(features.key(17), "rank_132");
    EXPECT_EQ(LinearFeatures({.centresPerDistance = 4, .rankFeatures = false}).count(), 13);
}

TEST(LinearFeatures, TheNormalisedStepMovesTheValueByEtaOfTheError) {
    const LinearFeatures features;
    std::vector<double> phi(static_cast<std::size_t>(features.count()));
    features.compute({400.0, 900.0, 1700.0}, phi);
    std::vector<double> weights(phi.size() * 3, 0.25);
    const int action = actionIndex(Action::Right);
    const double before = linearActionValues(weights, phi)[1];
    const double delta = 2.0 - before, eta = 0.5;
    addLinearStep(weights, phi, action, normalisedStepSize(eta, phi) * delta);
    const auto after = linearActionValues(weights, phi);
    EXPECT_NEAR(after[1], before + eta * delta, 1e-12);
    EXPECT_DOUBLE_EQ(after[0], before);  // the other actions' weights are untouched
    EXPECT_DOUBLE_EQ(after[2], before);
}

TEST(LinearFeatures, OneHotFeaturesMakeItTheTabularRule) {
    std::vector<double> phi{0.0, 1.0, 0.0};
    std::vector<double> weights(9, 0.0);
    weights[qTableIndex(1, 2)] = 4.0;
    addLinearStep(weights, phi, 2, normalisedStepSize(0.5, phi) * (10.0 - 4.0));
    EXPECT_EQ(weights[qTableIndex(1, 2)], 7.0);  // (1 - eta) 4 + eta 10
}

}  // namespace
}  // namespace qnav
