// The traces on their own: marking, decaying, Watkins' cut as a decay by 0, and the update that
// moves every traced entry by the same step times its trace.
#include "core/learning/EligibilityTraces.h"

#include <gtest/gtest.h>

#include <vector>

namespace qnav {
namespace {

TEST(EligibilityTraces, AVisitMarksItsTraceReplacingOrAccumulating) {
    EligibilityTraces replacing(6), accumulating(6);
    for (EligibilityTraces* t : {&replacing, &accumulating}) {
        const TraceKind kind = t == &replacing ? TraceKind::Replacing : TraceKind::Accumulating;
        t->mark(4, kind);
        t->decay(0.5);
        t->mark(4, kind);
    }
    EXPECT_EQ(replacing.trace(4), 1.0);
    EXPECT_EQ(accumulating.trace(4), 1.5);
    EXPECT_EQ(replacing.active().size(), 1u);
}

TEST(EligibilityTraces, TheUpdateMovesEveryTracedEntryByTheStepTimesItsTrace) {
    EligibilityTraces traces(6);
    traces.mark(1, TraceKind::Replacing);
    traces.decay(0.25);
    traces.mark(5, TraceKind::Replacing);
    std::vector<double> values{1, 1, 1, 1, 1, 1};
    traces.addTo(values, 2.0);
    EXPECT_EQ(values, (std::vector<double>{1, 1.5, 1, 1, 1, 3}));
    ASSERT_EQ(traces.active().size(), 2u);
    EXPECT_EQ(traces.active()[0], 1u);  // in the order first marked
    EXPECT_EQ(traces.active()[1], 5u);
}

TEST(EligibilityTraces, ACutOrAClearForgetsEveryTrace) {
    EligibilityTraces traces(3);
    traces.mark(0, TraceKind::Accumulating);
    traces.mark(2, TraceKind::Accumulating);
    traces.decay(0.0);  // Watkins' cut
    EXPECT_TRUE(traces.active().empty());
    EXPECT_EQ(traces.trace(0), 0.0);
    traces.mark(2, TraceKind::Replacing);
    traces.clear();
    EXPECT_EQ(traces.trace(2), 0.0);
    std::vector<double> values{1, 2, 3};
    traces.addTo(values, 10.0);
    EXPECT_EQ(values, (std::vector<double>{1, 2, 3}));
}

TEST(EligibilityTraces, NegligibleTracesAreDropped) {
    EligibilityTraces traces(3);
    traces.mark(1, TraceKind::Replacing);
    int decays = 0;
    while (!traces.active().empty() && decays < 100) {
        traces.decay(0.5);
        ++decays;
    }
    EXPECT_EQ(decays, 20);  // 0.5^20 < 1e-6 <= 0.5^19
    EXPECT_EQ(traces.trace(1), 0.0);
}

}  // namespace
}  // namespace qnav
