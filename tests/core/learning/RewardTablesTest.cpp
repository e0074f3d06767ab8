// The paper's reward tables (Figs. 5 and 6), as listed in docs/algorithm.md.
#include "core/learning/RewardTables.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

struct PaperRow {
    const char* state;
    double health[3];     // L R F
    double subHealth[3];  // L R F
};

// Transcribed in the paper's own row order.
constexpr PaperRow kPaper[] = {
    {"123", {0, 1, 5}, {-3, -1, 0}}, {"321", {5, 1, 0}, {0, -1, -3}},
    {"132", {0, 5, 1}, {-3, 0, -1}}, {"312", {5, 0, 1}, {0, -3, -1}},
    {"213", {1, 0, 5}, {-1, -3, 0}}, {"231", {1, 5, 0}, {-1, 0, -3}},
};

TEST(RewardTables, PaperTablesMatchFigures5And6) {
    const RewardTables tables = RewardTables::paper();
    for (const auto& row : kPaper) {
        const int s = *rankStateFromLabel(row.state);
        for (int a = 0; a < 3; ++a) {
            const auto action = static_cast<Action>(a);
            EXPECT_EQ(tables.health[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)],
                      row.health[a])
                << row.state << " " << actionLetter(action);
            EXPECT_EQ(tables.subHealth[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)],
                      row.subHealth[a])
                << row.state << " " << actionLetter(action);
            EXPECT_EQ(tables.reward(s, action, false), row.health[a]);
            EXPECT_EQ(tables.reward(s, action, true), row.subHealth[a]);
        }
    }
}

TEST(RewardTables, TheStructureThePaperDescribes) {
    // Health: turning toward (or driving toward) the largest distance earns 5; the action toward
    // the smallest earns 0. Sub-health: the action toward the smallest distance costs 3.
    const RewardTables tables = RewardTables::paper();
    for (int s = 0; s < kRankStateCount; ++s) {
        const auto& health = tables.health[static_cast<std::size_t>(s)];
        const auto& sub = tables.subHealth[static_cast<std::size_t>(s)];
        // L looks left (rank digit 0), R right (digit 1), F front (digit 2).
        const std::string_view label = kRankStateLabels[static_cast<std::size_t>(s)];
        for (int a = 0; a < 3; ++a) {
            const char rank = label[static_cast<std::size_t>(a)];
            const double h = health[static_cast<std::size_t>(a)];
            const double u = sub[static_cast<std::size_t>(a)];
            const double expectedHealth = rank == '3' ? 5.0 : (rank == '2' ? 1.0 : 0.0);
            const double expectedSub = rank == '3' ? 0.0 : (rank == '2' ? -1.0 : -3.0);
            EXPECT_EQ(h, expectedHealth) << label << " " << a;
            EXPECT_EQ(u, expectedSub) << label << " " << a;
        }
    }
}

TEST(RewardTables, Equality) {
    RewardTables tables = RewardTables::paper();
    EXPECT_EQ(tables, RewardTables::paper());
    tables.subHealth[2][1] = -10.0;
    EXPECT_NE(tables, RewardTables::paper());
    EXPECT_EQ(tables.reward(2, Action::Right, true), -10.0);
    EXPECT_EQ(tables.reward(2, Action::Right, false), 0.0);
}

}  // namespace
}  // namespace qnav
