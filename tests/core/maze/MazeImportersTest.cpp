// importMazeFile and the format detection: a file is imported by its extension or a named
// format, named after the file; files that cannot be read give errors.
#include "core/maze/MazeImporters.h"

#include "tests/core/maze/GridEdges.h"
#include "tests/core/maze/ImportSamples.h"
#include "tests/core/maze/LoadResultChecks.h"
#include "tests/core/maze/TextGrid.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;

class MazeImportFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("qnav-import-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& bytes) {
        const fs::path path = dir_ / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path;
    }
    fs::path dir_;
};

TEST_F(MazeImportFile, TheFormatFollowsTheExtension) {
    EXPECT_EQ(mazeFileFormatFromExtension("a/b.TXT"), MazeFileFormat::MicromouseText);
    EXPECT_EQ(mazeFileFormatFromExtension("b.maz"), MazeFileFormat::MazBinary);
    EXPECT_EQ(mazeFileFormatFromExtension("b.map"), MazeFileFormat::AriaMap);
    EXPECT_EQ(mazeFileFormatFromExtension("b.json"), MazeFileFormat::QnavJson);
    EXPECT_EQ(mazeFileFormatFromExtension("b.dat"), std::nullopt);
    for (auto format : {MazeFileFormat::QnavJson, MazeFileFormat::MicromouseText,
                        MazeFileFormat::MazBinary, MazeFileFormat::AriaMap})
        EXPECT_EQ(mazeFileFormatFromName(mazeFileFormatName(format)), format);
    EXPECT_EQ(mazeFileFormatFromName("qnav"), MazeFileFormat::QnavJson);
    EXPECT_EQ(mazeFileFormatFromName("png"), std::nullopt);
}

TEST_F(MazeImportFile, ImportsEachFormatNamedAfterTheFile) {
    const fs::path sample = kMicromouseDir / "competition-16x16.txt";
    const auto micromouse = importMazeFile(sample, {});
    ASSERT_TRUE(micromouse.ok()) << describe(micromouse);
    EXPECT_EQ(micromouse.value->name, "competition-16x16");
    EXPECT_EQ(micromouse.value->extraKeys.at("description"),
              "Imported from competition-16x16.txt: micromouse text maze, 16 x 16 cells of 900 mm");
    const auto half = importMazeFile(kMicromouseDir / "half-size-32x32.txt", {});
    ASSERT_TRUE(half.ok()) << describe(half);
    EXPECT_EQ(half.value->extraKeys.at("description"),
              "Imported from half-size-32x32.txt: micromouse text maze, 32 x 32 cells of 900 mm");

    const auto maz = importMazeFile(write("known.maz", mazBytes(knownMazLayout())), {});
    ASSERT_TRUE(maz.ok()) << describe(maz);
    EXPECT_EQ(maz.value->walls.size(), 6u);

    const auto aria = importMazeFile(kTestDataDir / "aria" / "room-with-inner-wall.map",
                                     {std::nullopt, 900.0, 0.5});
    ASSERT_TRUE(aria.ok()) << describe(aria);
    EXPECT_EQ(aria.value->name, "room-with-inner-wall");
    EXPECT_EQ(aria.value->walls[0], (Wall{{-1.0, -1.0}, {3.0, -1.0}}));

    // A named format overrides the extension.
    const fs::path odd = write("maze.dat", readFile(sample));
    EXPECT_FALSE(importMazeFile(odd, {}).ok());
    const auto named = importMazeFile(odd, {MazeFileFormat::MicromouseText, 1000.0, 1.0});
    ASSERT_TRUE(named.ok()) << describe(named);
    EXPECT_EQ(named.value->start.positionM, Vec2(0.5, 0.5));

    // A QNav file is loaded as it is, and the saved import loads back equal.
    const fs::path saved = dir_ / "saved.json";
    saveMazeFile(*micromouse.value, saved);
    const auto reloaded = importMazeFile(saved, {});
    ASSERT_TRUE(reloaded.ok()) << describe(reloaded);
    EXPECT_EQ(*reloaded.value, *micromouse.value);
}

TEST_F(MazeImportFile, TheMazFixtureIsTheCompetitionMazeOfTheTextFixture) {
    // tests/data/maz/competition-16x16.maz records the walls of micromouse/competition-16x16.txt
    // (S in the corner, G the centre cells, which are also the .maz defaults): the same maze.
    const fs::path mazFile = kTestDataDir / "maz" / "competition-16x16.maz";
    ASSERT_EQ(fs::file_size(mazFile), kMazFileBytes);
    const auto maz = importMazeFile(mazFile, {});
    const auto text = importMazeFile(kMicromouseDir / "competition-16x16.txt", {});
    ASSERT_TRUE(maz.ok()) << describe(maz);
    ASSERT_TRUE(text.ok()) << describe(text);
    EXPECT_TRUE(maz.issues.empty()) << describe(maz);  // every wall seen from both sides
    EXPECT_EQ(unitEdgesOf(*maz.value, 0.9),
              readTextGrid(readFile(kMicromouseDir / "competition-16x16.txt")).edges);
    EXPECT_EQ(maz.value->walls, text.value->walls);
    EXPECT_EQ(maz.value->start, text.value->start);
    EXPECT_EQ(maz.value->exit, text.value->exit);
}

TEST_F(MazeImportFile, TheAriaFixtureHasItsLinesStartAndGoal) {
    // tests/data/aria/room-with-inner-wall.map: an 8 x 6 m room (mm), a 4.5 m wall across from
    // its south side at x = 2 m, the robot at the origin facing north, the goal at (5, 3) m.
    const auto result = importMazeFile(kTestDataDir / "aria" / "room-with-inner-wall.map", {});
    ASSERT_TRUE(result.ok()) << describe(result);
    EXPECT_TRUE(result.issues.empty()) << describe(result);
    const std::vector<Wall> expected{{{-2.0, -2.0}, {6.0, -2.0}},
                                     {{6.0, -2.0}, {6.0, 4.0}},
                                     {{6.0, 4.0}, {-2.0, 4.0}},
                                     {{-2.0, 4.0}, {-2.0, -2.0}},
                                     {{2.0, -2.0}, {2.0, 2.5}}};
    EXPECT_EQ(result.value->walls, expected);
    EXPECT_EQ(result.value->start, (StartPose{{0.0, 0.0}, 90.0}));
    EXPECT_TRUE(result.value->exit.contains({5.0, 3.0}));
    EXPECT_NEAR(result.value->exit.maxM.x() - result.value->exit.minM.x(), kAriaGoalSquareM, 1e-12);
}

TEST_F(MazeImportFile, UnreadableFilesGiveErrors) {
    EXPECT_TRUE(mentions(firstError(importMazeFile(dir_ / "missing.txt", {})), "no such file"));
    EXPECT_TRUE(mentions(firstError(importMazeFile(dir_, {MazeFileFormat::MazBinary})), "folder"));
    EXPECT_TRUE(mentions(firstError(importMazeFile(write("x.png", "abc"), {})), "extension"));
    const fs::path huge = dir_ / "huge.txt";
    fs::resize_file(write("huge.txt", ""), kMaxMazeFileBytes + 100);
    EXPECT_TRUE(mentions(firstError(importMazeFile(huge, {})), "larger"));
}

}  // namespace
}  // namespace qnav
