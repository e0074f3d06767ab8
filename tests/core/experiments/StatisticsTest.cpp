// Wilson intervals and type-7 quartiles against values computed by hand (and by R's
// prop.test(correct = FALSE) / quantile()).
#include "core/experiments/Statistics.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

TEST(WilsonInterval, MatchesTheClosedForm) {
    const Proportion half = wilsonInterval(5, 10);
    EXPECT_DOUBLE_EQ(half.estimate, 0.5);
    EXPECT_NEAR(half.low, 0.236593090512564, 1e-12);
    EXPECT_NEAR(half.high, 0.7634069094874361, 1e-12);
    const Proportion most = wilsonInterval(97, 100);
    EXPECT_NEAR(most.low, 0.9154806357094724, 1e-12);
    EXPECT_NEAR(most.high, 0.9897454759759611, 1e-12);
}

TEST(WilsonInterval, StaysInsideZeroToOneAndIsNotEmptyAtTheEnds) {
    const Proportion none = wilsonInterval(0, 10);
    EXPECT_DOUBLE_EQ(none.low, 0.0);
    EXPECT_NEAR(none.high, 0.2775327998628892, 1e-12);
    const Proportion all = wilsonInterval(10, 10);
    EXPECT_NEAR(all.low, 0.7224672001371107, 1e-12);
    EXPECT_LE(all.high, 1.0);
    EXPECT_GT(all.high, 0.999999);
    const Proportion nothing = wilsonInterval(0, 0);
    EXPECT_DOUBLE_EQ(nothing.low, 0.0);
    EXPECT_DOUBLE_EQ(nothing.high, 1.0);
}

TEST(WilsonInterval, NarrowsWithMoreTrials) {
    const Proportion few = wilsonInterval(8, 10);
    const Proportion many = wilsonInterval(80, 100);
    EXPECT_LT(many.high - many.low, few.high - few.low);
    EXPECT_LT(many.low, 0.8);
    EXPECT_GT(many.high, 0.8);
}

TEST(Quartiles, InterpolateLikeRAndNumPy) {
    const Quartiles q = quartiles({4, 1, 3, 2});
    EXPECT_DOUBLE_EQ(q.minimum, 1);
    EXPECT_DOUBLE_EQ(q.lower, 1.75);
    EXPECT_DOUBLE_EQ(q.median, 2.5);
    EXPECT_DOUBLE_EQ(q.upper, 3.25);
    EXPECT_DOUBLE_EQ(q.maximum, 4);
    EXPECT_DOUBLE_EQ(q.mean, 2.5);
    EXPECT_DOUBLE_EQ(q.lowDecile, 1.3);
    EXPECT_DOUBLE_EQ(q.highDecile, 3.7);
    EXPECT_EQ(q.count, 4u);
    const Quartiles odd = quartiles({7, 1, 3});
    EXPECT_DOUBLE_EQ(odd.lower, 2);
    EXPECT_DOUBLE_EQ(odd.median, 3);
    EXPECT_DOUBLE_EQ(odd.upper, 5);
    EXPECT_DOUBLE_EQ(odd.maximum, 7);
}

TEST(Quartiles, OfNothingAndOfOneValue) {
    const Quartiles empty = quartiles({});
    EXPECT_EQ(empty.count, 0u);
    EXPECT_DOUBLE_EQ(empty.median, 0);
    const Quartiles one = quartiles({42});
    EXPECT_DOUBLE_EQ(one.lower, 42);
    EXPECT_DOUBLE_EQ(one.upper, 42);
}

TEST(Statistics, TheMedianIsTheHalfQuantile) {
    EXPECT_EQ(quartiles({}).median, 0.0);
    EXPECT_EQ(quartiles({3.0}).median, 3.0);
    EXPECT_EQ(quartiles({5.0, 1.0, 3.0}).median, 3.0);
    EXPECT_EQ(quartiles({4.0, 1.0, 3.0, 2.0}).median, 2.5);  // the mean of the middle two
}

}  // namespace
}  // namespace qnav
