// The paper's rank state [left right front], its tie rule, and the two extra encodings.
#include "core/learning/StateEncoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <set>
#include <string>

namespace qnav {
namespace {

std::string rankLabel(const GroupedDistances& d) {
    const auto r = rankVector(d);
    return std::to_string(r[0]) + std::to_string(r[1]) + std::to_string(r[2]);
}

TEST(StateEncoder, ThePapersExample) {
    // (left, right, front) = (320, 750, 600) mm gives [1 3 2].
    const GroupedDistances d{320.0, 750.0, 600.0};
    EXPECT_EQ(rankVector(d), (std::array<int, 3>{1, 3, 2}));
    EXPECT_EQ(kRankStateLabels[static_cast<std::size_t>(rankStateIndex(d))], "132");
    EXPECT_EQ(rankStateIndex(d), 1);
    const StateEncoder encoder(StateEncoding::Rank, 300.0, 1000.0);
    EXPECT_EQ(encoder.label(encoder.encode(d)), "132");
}

TEST(StateEncoder, AllSixPermutations) {
    const struct {
        double left, right, front;
        const char* label;
    } cases[] = {
        {100, 200, 300, "123"}, {100, 300, 200, "132"}, {200, 100, 300, "213"},
        {200, 300, 100, "231"}, {300, 100, 200, "312"}, {300, 200, 100, "321"},
    };
    std::set<int> indices;
    for (const auto& c : cases) {
        const GroupedDistances d{c.left, c.right, c.front};
        EXPECT_EQ(rankLabel(d), c.label);
        const int index = rankStateIndex(d);
        EXPECT_EQ(kRankStateLabels[static_cast<std::size_t>(index)], c.label);
        EXPECT_EQ(rankStateFromLabel(c.label), index);
        indices.insert(index);
    }
    EXPECT_EQ(indices.size(), 6u);
    // Canonical row order.
    EXPECT_EQ(kRankStateLabels,
              (std::array<std::string_view, 6>{"123", "132", "213", "231", "312", "321"}));
}

TEST(StateEncoder, OnlyTheOrderMatters) {
    // Scaling or shifting the distances keeps the state.
    EXPECT_EQ(rankLabel({320, 750, 600}), rankLabel({3200, 7500, 6000}));
    EXPECT_EQ(rankLabel({320, 750, 600}), rankLabel({101, 4335, 102}));
    EXPECT_EQ(rankLabel({1000, 999, 998}), "321");
}

TEST(StateEncoder, TiesGoLeftThenRightThenFront) {
    // The documented rule: equal distances are ranked in the order left, right, front.
    EXPECT_EQ(rankLabel({500, 500, 900}), "123");
    EXPECT_EQ(rankLabel({700, 700, 700}), "123");
    EXPECT_EQ(rankLabel({500, 900, 500}), "132");  // left and front tie: left smaller
    EXPECT_EQ(rankLabel({900, 500, 500}), "312");  // right and front tie: right smaller
    EXPECT_EQ(rankLabel({500, 500, 100}), "231");  // front smallest, then left before right
    EXPECT_EQ(rankLabel({900, 900, 100}), "231");
    EXPECT_EQ(rankLabel({100, 900, 900}), "123");
    EXPECT_EQ(rankLabel({900, 100, 900}), "213");
    EXPECT_EQ(rankLabel({100, 100, 900}), "123");
    // Whatever the ties, the result is always a permutation of 1, 2, 3.
    for (double l : {100.0, 200.0, 300.0})
        for (double r : {100.0, 200.0, 300.0})
            for (double f : {100.0, 200.0, 300.0}) {
                auto ranks = rankVector({l, r, f});
                std::sort(ranks.begin(), ranks.end());
                EXPECT_EQ(ranks, (std::array<int, 3>{1, 2, 3}));
                const int index = rankStateIndex({l, r, f});
                EXPECT_GE(index, 0);
                EXPECT_LT(index, 6);
                EXPECT_EQ(kRankStateLabels[static_cast<std::size_t>(index)], rankLabel({l, r, f}));
            }
}

TEST(StateEncoder, LabelsParse) {
    for (int i = 0; i < kRankStateCount; ++i)
        EXPECT_EQ(rankStateFromLabel(kRankStateLabels[static_cast<std::size_t>(i)]), i);
    EXPECT_FALSE(rankStateFromLabel("111").has_value());
    EXPECT_FALSE(rankStateFromLabel("12").has_value());
    EXPECT_FALSE(rankStateFromLabel("").has_value());
}

TEST(StateEncoder, RankEncoding) {
    const StateEncoder encoder(StateEncoding::Rank, 300.0, 1000.0);
    EXPECT_EQ(encoder.stateCount(), 6);
    for (int i = 0; i < 6; ++i)
        EXPECT_EQ(encoder.label(i), kRankStateLabels[static_cast<std::size_t>(i)]);
    // Health does not matter to the rank encoding.
    EXPECT_EQ(encoder.encode({100, 200, 300}), encoder.encode({1000, 2000, 3000}));
}

TEST(StateEncoder, RankHealthEncoding) {
    const StateEncoder encoder(StateEncoding::RankHealth, 300.0, 1000.0);
    EXPECT_EQ(encoder.stateCount(), 12);
    // Health: every distance at least 300 mm.
    const int healthy = encoder.encode({320, 750, 600});
    EXPECT_EQ(healthy, 1);
    EXPECT_EQ(encoder.label(healthy), "132h");
    EXPECT_EQ(encoder.encode({300, 750, 600}), 1);  // exactly 300 is health
    // Sub-health: any distance below 300 mm.
    const int sick = encoder.encode({299, 750, 600});
    EXPECT_EQ(sick, 7);
    EXPECT_EQ(encoder.label(sick), "132s");
    EXPECT_EQ(encoder.label(encoder.encode({900, 800, 250})), "321s");
    std::set<std::string> labels;
    for (int i = 0; i < 12; ++i)
        labels.insert(encoder.label(i));
    EXPECT_EQ(labels.size(), 12u);
    EXPECT_EQ(encoder.label(0), "123h");
    EXPECT_EQ(encoder.label(11), "321s");
}

TEST(StateEncoder, BinnedEncoding) {
    const StateEncoder encoder(StateEncoding::Binned, 300.0, 1000.0);
    EXPECT_EQ(encoder.stateCount(), 60);
    // near < 300 <= mid < 1000 <= far, labelled left, right, front, then the rank state.
    EXPECT_EQ(encoder.label(encoder.encode({100, 500, 2000})), "nmf123");
    EXPECT_EQ(encoder.label(encoder.encode({299.9, 300, 999.9})), "nmm123");
    EXPECT_EQ(encoder.label(encoder.encode({1000, 4335, 100})), "ffn231");
    // Tied levels keep the order of the distances: which mid side is the more open.
    EXPECT_EQ(encoder.label(encoder.encode({450, 400, 800})), "mmm213");
    EXPECT_EQ(encoder.label(encoder.encode({400, 450, 800})), "mmm123");
    EXPECT_EQ(encoder.label(encoder.encode({700, 400, 500})), "mmm312");
    EXPECT_EQ(encoder.encode({100, 100, 100}), 0);
    EXPECT_EQ(encoder.encode({2000, 2000, 2000}), 54);  // "fff123", the first of the last six
    EXPECT_EQ(encoder.encode({3000, 2000, 1500}), 59);  // "fff321"
    // The thresholds follow the encoder's settings.
    const StateEncoder wide(StateEncoding::Binned, 500.0, 2000.0);
    EXPECT_EQ(wide.label(wide.encode({400, 1500, 2500})), "nmf123");
}

TEST(StateEncoder, EveryBinnedStateRefinesTheRankStateItNames) {
    const StateEncoder encoder(StateEncoding::Binned, 300.0, 1000.0);
    const StateEncoder rank(StateEncoding::Rank, 300.0, 1000.0);
    // One distance per level, a little apart so that every order within a level can be made.
    const std::array<std::array<double, 3>, 3> perLevel{
        {{100, 150, 200}, {400, 500, 600}, {1500, 2000, 2500}}};
    std::set<int> reached;
    for (int l = 0; l < 3; ++l)
        for (int r = 0; r < 3; ++r)
            for (int f = 0; f < 3; ++f)
                for (int ol = 0; ol < 3; ++ol)
                    for (int orr = 0; orr < 3; ++orr)
                        for (int of = 0; of < 3; ++of) {
                            const GroupedDistances d{perLevel[l][ol], perLevel[r][orr],
                                                     perLevel[f][of]};
                            const int state = encoder.encode(d);
                            ASSERT_GE(state, 0);
                            ASSERT_LT(state, 60);
                            reached.insert(state);
                            const std::string label = encoder.label(state);
                            const std::string levels{"nmf"[l], "nmf"[r], "nmf"[f]};
                            EXPECT_EQ(label.substr(0, 3), levels);
                            EXPECT_EQ(label.substr(3), rank.label(rank.encode(d)));
                        }
    EXPECT_EQ(reached.size(), 60u);  // every state can be met, and no two labels are alike
    std::set<std::string> labels;
    for (int i = 0; i < 60; ++i)
        labels.insert(encoder.label(i));
    EXPECT_EQ(labels.size(), 60u);
    EXPECT_EQ(stateVectorText("mmf213"), "m m f [2 1 3]");
}

TEST(StateEncoder, EncodingNames) {
    EXPECT_EQ(encodingName(StateEncoding::Rank), "rank");
    EXPECT_EQ(encodingName(StateEncoding::RankHealth), "rank_health");
    EXPECT_EQ(encodingName(StateEncoding::Binned), "binned");
}

TEST(StateEncoder, VectorTextIsHowThePaperWritesStates) {
    EXPECT_EQ(stateVectorText("132"), "[1 3 2]");
    EXPECT_EQ(stateVectorText("231s"), "[2 3 1] sub");
    EXPECT_EQ(stateVectorText("231h"), "[2 3 1] health");
    EXPECT_EQ(stateVectorText("nmf"), "n m f");
}

}  // namespace
}  // namespace qnav
