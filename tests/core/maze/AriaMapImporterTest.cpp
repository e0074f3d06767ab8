// The ARIA map importer: the LINES section gives the walls, the RobotHome and Goal cairns the
// start and the exit; the scale multiplies the map, and bad lines give located errors.
#include "core/maze/MazeImporters.h"

#include "core/common/Rng.h"
#include "tests/core/maze/ImportSamples.h"
#include "tests/core/maze/LoadResultChecks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace qnav {
namespace {

TEST(AriaImport, ReadsLinesStartAndGoal) {
    const auto result = importAriaMap(kAriaMap);
    ASSERT_TRUE(result.ok()) << describe(result);
    const Maze& maze = *result.value;
    const std::vector<Wall> expected{{{-2.0, -2.0}, {6.0, -2.0}},
                                     {{6.0, -2.0}, {6.0, 4.0}},
                                     {{6.0, 4.0}, {-2.0, 4.0}},
                                     {{-2.0, 4.0}, {-2.0, -2.0}}};
    EXPECT_EQ(maze.walls, expected);
    EXPECT_EQ(maze.start.positionM, Vec2(0.0, 0.0));
    EXPECT_EQ(maze.start.headingDeg, 90.0);
    EXPECT_NEAR(maze.exit.minM.x(), 4.6, 1e-12);
    EXPECT_NEAR(maze.exit.maxM.x(), 5.4, 1e-12);
    EXPECT_NEAR(maze.exit.minM.y(), 2.6, 1e-12);
    EXPECT_NEAR(maze.exit.maxM.y(), 3.4, 1e-12);
    EXPECT_TRUE(result.issues.empty()) << describe(result);
}

TEST(AriaImport, TheScaleMultipliesTheMap) {
    const auto result = importAriaMap(kAriaMap, 0.5);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.value->walls[0], (Wall{{-1.0, -1.0}, {3.0, -1.0}}));
    // The goal moves with the map; the exit square keeps its size.
    EXPECT_NEAR(result.value->exit.minM.x(), 2.5 - kAriaGoalSquareM / 2, 1e-12);
    EXPECT_NEAR(result.value->exit.maxM.x(), 2.5 + kAriaGoalSquareM / 2, 1e-12);
}

TEST(AriaImport, WithoutRobotHomeTheStartIsTheOriginHeadingEast) {
    std::string text = kAriaMap;
    text.erase(text.find("Cairn: RobotHome"), text.find("Cairn: Goal") - text.find("Cairn: Robot"));
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.value->start, (StartPose{{0.0, 0.0}, 0.0}));
    EXPECT_TRUE(hasWarningContaining(result, "RobotHome"));
}

TEST(AriaImport, AcceptsAPlainGoalAndLinesWithoutHeaderCounts) {
    const std::string text =
        "2D-Map\r\n"
        "Cairn: Goal 2500 0 0 \"\" ICON \"g\"\r\n"
        "LINES\r\n"
        "-1000 -1000 3000 -1000\r\n"
        "-1000 1000 3000 1000\r\n"
        "1500 0 1500 0\r\n";
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_EQ(result.value->walls.size(), 2u);  // the zero-length line skipped
    const auto zero = std::find_if(result.issues.begin(), result.issues.end(),
                                   [](const Issue& i) { return mentions(i, "zero length"); });
    ASSERT_NE(zero, result.issues.end());
    EXPECT_EQ(zero->place, "line 6, column 1");
    EXPECT_TRUE(result.value->exit.contains({2.5, 0.0}));
}

// Found by fuzz_aria_map: a goal within the coordinate limit whose 0.8 m exit square reaches
// past it gave a maze that imported but could not be saved and opened again.
TEST(AriaImport, AGoalWhoseExitWouldPassTheCoordinateLimitIsAnError) {
    const std::string text =
        "2D-Map\n"
        "Cairn: Goal 2500 999800 0 \"\" ICON \"g\"\n"
        "LINES\n"
        "-1000 -1000 3000 -1000\n";
    const auto result = importAriaMap(text);
    ASSERT_FALSE(result.ok());
    const auto goal = std::find_if(result.issues.begin(), result.issues.end(),
                                   [](const Issue& i) { return mentions(i, "exit square"); });
    ASSERT_NE(goal, result.issues.end()) << describe(result);
    EXPECT_EQ(goal->place, "line 2, column 1");
    // Just inside: the square's edge on the limit is accepted.
    const std::string inside =
        "2D-Map\nCairn: Goal 2500 999600 0 \"\" ICON \"g\"\nLINES\n-1000 -1000 3000 -1000\n";
    const auto accepted = importAriaMap(inside);
    ASSERT_TRUE(accepted.ok()) << describe(accepted);
    EXPECT_NEAR(accepted.value->exit.maxM.y(), 1000.0, 1e-9);
}

TEST(AriaImport, ANumLinesMismatchIsAWarning) {
    std::string text = kAriaMap;
    text.replace(text.find("NumLines: 4"), 11, "NumLines: 5");
    const auto result = importAriaMap(text);
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_TRUE(hasWarningContaining(result, "NumLines says 5"));
}

TEST(AriaImport, BadMapsGiveLocatedErrors) {
    auto edited = [](const std::string& from, const std::string& to) {
        std::string text = kAriaMap;
        text.replace(text.find(from), from.size(), to);
        return text;
    };
    const BadText cases[] = {
        {"empty", "", "line 1, column 1", "empty"},
        {"no goal", edited("Cairn: GoalWithHeading", "Cairn: Dock"), "", "no goal"},
        {"no lines", "2D-Map\nCairn: Goal 0 0 0\nDATA\n1 2\n", "", "LINES"},
        {"bad number", edited("6000 -2000 6000 4000", "6000 -2000 6x00 4000"), "line 14, column 12",
         "6x00"},
        {"three numbers", edited("6000 -2000 6000 4000", "6000 -2000 6000"), "line 14, column 16",
         "4 numbers"},
        {"five numbers", edited("6000 -2000 6000 4000", "6000 -2000 6000 4000 7"),
         "line 14, column 22", "4 numbers"},
        {"overflow", edited("6000 -2000 6000 4000", "6000 -2000 1e400 4000"), "line 14, column 12",
         "1e400"},
        {"too far", edited("6000 -2000 6000 4000", "6000 -2000 2000000 4000"), "line 14, column 12",
         "beyond"},
        {"nan goal", edited("GoalWithHeading 5000", "GoalWithHeading nan"), "line 10, column 24",
         "nan"},
        {"bad NumLines", edited("NumLines: 4", "NumLines: four"), "line 7, column 11", "four"},
        {"nul", edited("LINES", std::string("LI\0ES", 5)), "line 12, column 3", "NUL"},
        {"start in a wall", edited("RobotHome 0 0", "RobotHome -2000 0"), "/start/position",
         "overlaps"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const auto issue = firstError(importAriaMap(c.text));
        EXPECT_EQ(issue.place, c.place) << issue.message;
        EXPECT_TRUE(mentions(issue, c.mentions)) << issue.message;
    }
    EXPECT_TRUE(mentions(firstError(importAriaMap(kAriaMap, 0.0)), "scale"));
    EXPECT_TRUE(
        mentions(firstError(importAriaMap(std::string(kMaxMazeFileBytes + 1, ' '))), "larger"));
}

TEST(AriaImport, JunkNeverCrashes) {
    Rng rng(11);
    for (int round = 0; round < 50; ++round) {
        std::string junk = round % 2 ? "2D-Map\nLINES\n" : "";
        const auto length = 1 + rng.uniformIndex(4000);
        for (std::uint64_t i = 0; i < length; ++i) {
            // Mostly digits, signs and spaces so that some lines parse as numbers.
            const char* const alphabet = "0123456789 -.e\n\t";
            junk += round % 3 ? alphabet[rng.uniformIndex(16)]
                              : static_cast<char>(1 + rng.uniformIndex(255));
        }
        const auto result = importAriaMap(junk);
        EXPECT_FALSE(result.ok());  // no goal, at least
        EXPECT_LE(result.issues.size(), 40u);
    }
}

}  // namespace
}  // namespace qnav
