// The ETA of long jobs: the rate of this job alone, and durations written for people.
#include "core/common/ProgressEstimate.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

TEST(ProgressEstimate, RemainingTimeFollowsThisJobsRate) {
    EXPECT_FALSE(remainingSeconds(0, 0, 100, 5.0).has_value());
    EXPECT_DOUBLE_EQ(*remainingSeconds(0, 25, 100, 10.0), 30.0);
    // 40 found done by a resume: 10 more in 5 s is 2 per second for the last 50.
    EXPECT_FALSE(remainingSeconds(40, 40, 100, 3.0).has_value());
    EXPECT_DOUBLE_EQ(*remainingSeconds(40, 50, 100, 5.0), 25.0);
    EXPECT_DOUBLE_EQ(*remainingSeconds(0, 100, 100, 9.0), 0.0);
}

TEST(ProgressEstimate, DurationsRoundToTheirLastUnit) {
    EXPECT_EQ(durationText(0.0), "0 s");
    EXPECT_EQ(durationText(8.4), "8 s");
    EXPECT_EQ(durationText(59.6), "1 min 00 s");
    EXPECT_EQ(durationText(185.0), "3 min 05 s");
    EXPECT_EQ(durationText(2 * 3600 + 7 * 60 + 20), "2 h 07 min");
    EXPECT_EQ(durationText(3599.7), "1 h 00 min");
    EXPECT_EQ(durationText(-3.0), "0 s");
}

}  // namespace
}  // namespace qnav
