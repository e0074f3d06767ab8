// Linear Q's steps.csv replayed by hand, as StepsCsvReplayTest does the table's: each learned
// row's Q before, its TD target and its new weights follow from the row's readings, its reward
// and the weights of the row before, with the features worked out here from their definition
// (Gaussians one spacing wide on each distance, a bias, a one-hot of the rank state). The same
// double arithmetic in the same order makes the comparison exact.
#include "core/config/ParamRegistry.h"
#include "core/runner/Simulation.h"

#include "tests/support/CsvRows.h"
#include "tests/support/RankByHand.h"
#include "tests/support/StepsCsvText.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace qnav {
namespace {

using testing::rankLabel;
using testing::Row;

constexpr int kCentres = 5;
constexpr double kMaxMm = 1800.0;
const char* const kRankStates[6] = {"123", "132", "213", "231", "312", "321"};
const char kLetters[3] = {'L', 'R', 'F'};

std::vector<double> features(double left, double right, double front) {
    const double spacing = kMaxMm / (kCentres - 1);
    std::vector<double> phi;
    for (double mm : {left, right, front}) {
        const double x = std::clamp(mm, 0.0, kMaxMm);
        for (int c = 0; c < kCentres; ++c) {
            const double z = (x - c * spacing) / spacing;
            phi.push_back(std::exp(-0.5 * z * z));
        }
    }
    phi.push_back(1.0);
    const std::string rank = rankLabel(left, right, front);
    for (const char* s : kRankStates)
        phi.push_back(rank == s ? 1.0 : 0.0);
    return phi;
}

std::vector<std::string> weightColumns() {
    std::vector<std::string> names;
    const char* distances[3] = {"left", "right", "front"};
    const double spacing = kMaxMm / (kCentres - 1);
    for (const char* d : distances)
        for (int c = 0; c < kCentres; ++c)
            names.push_back(std::string(d) + "_" + std::to_string(std::lround(c * spacing)) + "mm");
    names.push_back("bias");
    for (const char* s : kRankStates)
        names.push_back(std::string("rank_") + s);
    return names;
}

using Weights = std::vector<std::array<double, 3>>;

Weights weightsOf(const Row& row, const std::vector<std::string>& features) {
    Weights w(features.size());
    for (std::size_t f = 0; f < features.size(); ++f)
        for (int a = 0; a < 3; ++a)
            w[f][static_cast<std::size_t>(a)] =
                row.number("w_" + features[f] + "_" + std::string(1, kLetters[a]));
    return w;
}

double valueOf(const Weights& w, const std::vector<double>& phi, int action) {
    double q = 0.0;
    for (std::size_t f = 0; f < phi.size(); ++f)
        q += phi[f] * w[f][static_cast<std::size_t>(action)];
    return q;
}

TEST(LinearStepsCsvReplay, EveryLearnedRowFollowsFromItsFeaturesAndTheRowBefore) {
    SimulationParams params;
    for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
             {"learner", "linear_q"}, {"rbf_centres", "5"}, {"rbf_max_mm", "1800"}}) {
        auto changed = setParameter(params, key, value);
        ASSERT_TRUE(changed.ok());
        params = *changed;
    }
    params.seed = 9;
    params.maxSteps = 300;
    params.episodes = 2;
    Simulation simulation(testing::bundledMaze(), params);
    simulation.runAll();
    std::vector<std::string> header;
    const auto rows = testing::csvRows(testing::stepsCsvOf(simulation), header);
    const std::vector<std::string> columns = weightColumns();
    ASSERT_EQ(header.size(), 22 + 3 * columns.size());
    ASSERT_GT(rows.size(), 300u);

    Weights w(columns.size(), {0.0, 0.0, 0.0});
    int learned = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& row = rows[k];
        const int action = row.integer("action");
        const Weights logged = weightsOf(row, columns);
        if (action == 3) {  // protection: nothing learned
            EXPECT_EQ(logged, w) << "row " << k;
            continue;
        }
        const auto phi =
            features(row.number("left_mm"), row.number("right_mm"), row.number("front_mm"));
        const auto nextPhi = features(row.number("next_left_mm"), row.number("next_right_mm"),
                                      row.number("next_front_mm"));
        const double before = valueOf(w, phi, action);
        ASSERT_EQ(row.number("q_sa_before"), before) << "row " << k;
        double bootstrap = 0.0;
        if (row.integer("escaped") == 0)
            bootstrap =
                std::max({valueOf(w, nextPhi, 0), valueOf(w, nextPhi, 1), valueOf(w, nextPhi, 2)});
        const double target = row.number("reward") + params.beta * bootstrap;
        double squared = 0.0;
        for (double v : phi)
            squared += v * v;
        const double step = params.eta / squared * (target - before);
        for (std::size_t f = 0; f < phi.size(); ++f)
            if (phi[f] != 0.0)
                w[f][static_cast<std::size_t>(action)] += step * phi[f];
        ASSERT_EQ(logged, w) << "row " << k;
        ASSERT_EQ(row.number("q_sa_after"), valueOf(w, phi, action)) << "row " << k;
        ++learned;
    }
    EXPECT_GT(learned, 300);
}

}  // namespace
}  // namespace qnav
