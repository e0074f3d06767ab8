// The run's one random source: the standard engine, and our own derivations from its raw bits.
#include "core/common/Rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

namespace qnav {
namespace {

TEST(Rng, IsTheStandardMersenneTwister64) {
    // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
    Rng rng(5489u);
    std::uint64_t value = 0;
    for (int i = 0; i < 10000; ++i)
        value = rng.next();
    EXPECT_EQ(value, 9981545732273789042ull);
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
    Rng a(42), b(42), c(43);
    bool anyDifferent = false;
    for (int i = 0; i < 100; ++i) {
        const std::uint64_t va = a.next();
        EXPECT_EQ(va, b.next());
        anyDifferent = anyDifferent || va != c.next();
    }
    EXPECT_TRUE(anyDifferent);
}

TEST(Rng, ReseedRestartsTheSequenceAndDropsTheSpareNormal) {
    Rng rng(9);
    const double first = rng.standardNormal();
    const double second = rng.standardNormal();
    rng.reseed(9);
    EXPECT_EQ(rng.standardNormal(), first);
    // After one draw a spare is held; reseeding must forget it.
    rng.reseed(9);
    (void)rng.standardNormal();
    EXPECT_EQ(rng.standardNormal(), second);
    rng.standardNormal();  // consumes a fresh pair's first value, leaving a spare
    rng.reseed(9);
    EXPECT_EQ(rng.standardNormal(), first);
}

TEST(Rng, Uniform01IsInTheHalfOpenUnitIntervalWithTheRightMean) {
    Rng rng(3);
    double sum = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double u = rng.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        sum += u;
    }
    // Standard error of the mean is 1/sqrt(12 n) ~ 0.00065; allow ~8 of them.
    EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(Rng, Uniform01UsesTheTop53Bits) {
    Rng a(11), b(11);
    const std::uint64_t raw = a.next();
    EXPECT_EQ(b.uniform01(), static_cast<double>(raw >> 11) * 0x1.0p-53);
}

TEST(Rng, UniformIndexCoversEveryValueEvenly) {
    Rng rng(5);
    std::array<int, 7> counts{};
    const int n = 70000;
    for (int i = 0; i < n; ++i) {
        const auto k = rng.uniformIndex(7);
        ASSERT_LT(k, 7u);
        ++counts[k];
    }
    for (int c : counts)
        EXPECT_NEAR(c, n / 7, 600);  // sd ~ 92
}

TEST(Rng, StandardNormalHasMeanZeroAndUnitVariance) {
    Rng rng(17);
    const int n = 200000;
    double sum = 0.0, sumSquares = 0.0;
    int beyondThree = 0;
    for (int i = 0; i < n; ++i) {
        const double x = rng.standardNormal();
        ASSERT_TRUE(std::isfinite(x));
        sum += x;
        sumSquares += x * x;
        beyondThree += std::abs(x) > 3.0 ? 1 : 0;
    }
    const double mean = sum / n;
    EXPECT_NEAR(mean, 0.0, 0.015);                         // se 0.0022
    EXPECT_NEAR(sumSquares / n - mean * mean, 1.0, 0.02);  // se 0.0032
    EXPECT_NEAR(beyondThree, 0.0027 * n, 120);             // expected 540, sd ~ 23
}

TEST(Rng, CategoricalFollowsTheWeightsAndNeverPicksAZero) {
    Rng rng(23);
    const std::array<double, 4> p{0.2, 0.0, 0.5, 0.3};
    std::array<int, 4> counts{};
    const int n = 100000;
    for (int i = 0; i < n; ++i)
        ++counts[rng.categorical(p)];
    EXPECT_EQ(counts[1], 0);
    EXPECT_NEAR(counts[0], 0.2 * n, 800);  // sd ~ 126
    EXPECT_NEAR(counts[2], 0.5 * n, 800);  // sd ~ 158
    EXPECT_NEAR(counts[3], 0.3 * n, 800);  // sd ~ 145
}

TEST(Rng, CategoricalToleratesWeightsThatDoNotSumToOne) {
    Rng rng(29);
    const std::array<double, 3> p{0.0, 2.0, 0.0};
    for (int i = 0; i < 1000; ++i)
        EXPECT_EQ(rng.categorical(p), 1u);
    // Rounding leftovers go to the last positive weight, never to a zero one.
    const std::array<double, 3> q{1.0 / 3, 1.0 / 3, 0.0};
    for (int i = 0; i < 1000; ++i)
        EXPECT_LT(rng.categorical(q), 2u);
}

TEST(Rng, CategoricalDrawsExactlyOneNumber) {
    Rng a(31), b(31);
    const std::array<double, 3> p{0.1, 0.3, 0.6};
    (void)a.categorical(p);
    (void)b.next();
    EXPECT_EQ(a.next(), b.next());
}

TEST(Rng, AStateGoesOnExactlyWhereItWasTaken) {
    Rng a(37);
    for (int i = 0; i < 1000; ++i)
        (void)a.next();
    (void)a.standardNormal();  // leaves a spare normal variate behind
    const Rng::State saved = a.state();
    EXPECT_TRUE(saved.hasSpareNormal);
    Rng b(1);
    ASSERT_TRUE(b.setState(saved));
    EXPECT_EQ(b.state(), saved);
    for (int i = 0; i < 100; ++i)
        EXPECT_EQ(a.standardNormal(), b.standardNormal());
    EXPECT_EQ(a.next(), b.next());
}

TEST(Rng, TheStatesTextIsTheLibrarysOwn) {
    Rng a(41);
    for (int i = 0; i < 1000; ++i)
        a.next();
    std::ostringstream library;
    std::mt19937_64 engine(41);
    engine.discard(1000);
    library << engine;
    EXPECT_EQ(a.state().engineText(), library.str());
    EXPECT_EQ(Rng::State::parseEngineText(library.str()), a.state().engineWords);
    EXPECT_EQ(Rng::State::parseEngineText(" 1\t2\n3 "), (std::vector<std::uint64_t>{1, 2, 3}));
    EXPECT_EQ(Rng::State::parseEngineText("12 not a state"), std::nullopt);
    EXPECT_EQ(Rng::State::parseEngineText("-1"), std::nullopt);
    EXPECT_EQ(Rng::State::parseEngineText("18446744073709551616"), std::nullopt);  // 2^64
    EXPECT_EQ(Rng::State::parseEngineText("1,2"), std::nullopt);
    EXPECT_EQ(Rng::State::parseEngineText(""), std::vector<std::uint64_t>{});
}

TEST(Rng, ABadStateChangesNothing) {
    Rng a(41);
    const Rng::State before = a.state();
    EXPECT_FALSE(a.setState({{1, 2, 3}, false, 0.0}));
    std::vector<std::uint64_t> extra = before.engineWords;
    extra.push_back(7);
    EXPECT_FALSE(a.setState({extra, false, 0.0}));
    EXPECT_FALSE(a.setState({{}, false, 0.0}));
    EXPECT_EQ(a.state(), before);
}

}  // namespace
}  // namespace qnav
