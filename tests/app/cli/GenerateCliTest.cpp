// qnav-cli generate as a user runs it: every kind it offers writes a maze that validate accepts
// and run runs on, the same arguments give the same bytes, and a size outside the generator's
// range exits 2 naming the option and the range, writing nothing.
#include "tests/app/cli/CliProcess.h"

#include "core/maze/MazeGenerators.h"
#include "core/maze/MazeJson.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::readFile;
using testing::shellQuoted;
using testing::writeFile;

constexpr char kSuiteTag[] = "generatecli";

class GenerateCliTest : public testing::CliProcessTest<kSuiteTag> {
  protected:
    /// `generate KIND OUT OPTIONS`, OUT a fresh file.
    static testing::CliResult generate(const std::string& kind, const fs::path& out,
                                       const std::string& options = "") {
        return cli("generate " + kind + " " + shellQuoted(out.string()) + " " + options);
    }
    static std::size_t entriesIn(const fs::path& dir) {
        return static_cast<std::size_t>(
            std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
    }
};

/// One generate command line and what it must make.
struct Generated {
    std::string kind;
    std::string options;
    std::string name;  ///< the maze's name in the file
};

std::vector<Generated> everyKind() {
    return {
        {"spiral", "", "Spiral 8 segments, 1100 mm corridors"},
        {"spiral", "--segments 5 --width-mm 450", ""},  // both at their smallest
        {"spiral", "--segments 40 --width-mm 5000", ""},
        {"spiral", "--segments 10 --width-mm 1200 --clockwise --rotate-deg 30", ""},
        {"spiral", "--style cones", ""},
        {"corridor", "", "Corridor with turns"},
        {"corridor", "--width-mm 450", "Corridor with turns"},  // the spiral's bounds
        {"corridor", "--width-mm 5000", "Corridor with turns"},
        {"room", "--seed 3", "Open room with obstacles"},
    };
}

/// The kinds generate names when given one it does not know, e.g. "(spiral, corridor or room)".
std::set<std::string> kindsNamedInTheMessage(const std::string& message) {
    const auto open = message.rfind('('), close = message.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open)
        return {};
    std::string list = message.substr(open + 1, close - open - 1);
    for (const std::string separator : {", ", " or "})
        for (auto at = list.find(separator); at != std::string::npos; at = list.find(separator))
            list.replace(at, separator.size(), " ");
    std::set<std::string> kinds;
    std::istringstream words(list);
    for (std::string word; words >> word;)
        kinds.insert(word);
    return kinds;
}

TEST_F(GenerateCliTest, TheCasesBelowCoverEveryKindOffered) {
    const fs::path out = fresh("unknown-kind").replace_extension(".json");
    const auto r = generate("labyrinth", out);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("qnav-cli: error: generate: unknown kind \"labyrinth\" (", 0), 0u)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
    const std::set<std::string> offered = kindsNamedInTheMessage(r.err);
    EXPECT_EQ(offered, (std::set<std::string>{"spiral", "corridor", "room"})) << r.err;
    std::set<std::string> covered;
    for (const auto& g : everyKind())
        covered.insert(g.kind);
    EXPECT_EQ(covered, offered);
}

TEST_F(GenerateCliTest, EveryKindWritesAMazeThatValidatesAndRuns) {
    for (const auto& g : everyKind()) {
        SCOPED_TRACE(g.kind + " " + g.options);
        const fs::path maze = fresh(g.kind).replace_extension(".json");
        const auto made = generate(g.kind, maze, g.options);
        ASSERT_EQ(made.status, 0) << made.err;
        const auto loaded = loadMazeFile(maze);
        ASSERT_TRUE(loaded.ok()) << loaded.errorText();
        if (!g.name.empty()) {
            EXPECT_EQ(loaded.value->name, g.name);
        }
        EXPECT_EQ(made.out,
                  "qnav-cli generate: wrote " + maze.string() + " (" + loaded.value->name + ")\n");

        const auto valid = cli("validate " + shellQuoted(maze.string()));
        EXPECT_EQ(valid.status, 0) << valid.err;
        EXPECT_EQ(valid.out.rfind(maze.string() + ": ok (" +
                                      std::to_string(loaded.value->walls.size()) + " walls, " +
                                      std::to_string(loaded.value->boxes.size()) + " boxes, " +
                                      std::to_string(loaded.value->cones.size()) + " cones)\n",
                                  0),
                  0u)
            << valid.out;

        const fs::path dir = fresh(g.kind + "-run");
        const auto run = cli("run --maze " + shellQuoted(maze.string()) +
                             " --seed 1 --steps 30 --out " + shellQuoted(dir.string()));
        ASSERT_EQ(run.status, 0) << run.err;
        EXPECT_EQ(run.out.rfind("qnav-cli run: 1 episode(s), ", 0), 0u) << run.out;
        const json summary = json::parse(readFile(dir / "summary.json"));
        EXPECT_EQ(summary.at("maze").at("file"), maze.string());
        EXPECT_EQ(summary.at("maze").at("name"), loaded.value->name);
        EXPECT_EQ(summary.at("params").at("max_steps"), 30);
    }
}

TEST_F(GenerateCliTest, SpiralOptionsReachTheGenerator) {
    // The file is the generator's maze for the spec the options describe, byte for byte.
    SpiralSpec spec;
    spec.segments = 12;
    spec.corridorWidthM = 0.9;
    spec.clockwise = true;
    spec.rotationDeg = 45;
    spec.style = SpiralSpec::Style::ConesAndBoxes;
    const fs::path maze = fresh("spec").replace_extension(".json");
    const auto r = generate(
        "spiral", maze, "--segments 12 --width-mm 900 --clockwise --rotate-deg 45 --style cones");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(maze), mazeToJson(makeSpiral(spec)));

    // --name and --description land in the file, over the generator's own.
    const fs::path named = fresh("named").replace_extension(".json");
    ASSERT_EQ(generate("room", named, "--name 'Lab room' --description 'Find the door'").status, 0);
    const auto loaded = loadMazeFile(named);
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded.value->name, "Lab room");
    EXPECT_EQ(json::parse(readFile(named)).at("description"), "Find the door");
}

TEST_F(GenerateCliTest, TheSameArgumentsGiveTheSameBytes) {
    for (const auto& g : everyKind()) {
        SCOPED_TRACE(g.kind + " " + g.options);
        const fs::path a = fresh("a").replace_extension(".json");
        const fs::path b = fresh("b").replace_extension(".json");
        ASSERT_EQ(generate(g.kind, a, g.options).status, 0);
        ASSERT_EQ(generate(g.kind, b, g.options).status, 0);
        const std::string bytes = readFile(a);
        EXPECT_FALSE(bytes.empty());
        EXPECT_EQ(bytes, readFile(b));
    }
    // The bytes do depend on the arguments: the room's seed places its obstacles.
    const fs::path seed3 = fresh("seed3").replace_extension(".json");
    const fs::path seed4 = fresh("seed4").replace_extension(".json");
    ASSERT_EQ(generate("room", seed3, "--seed 3").status, 0);
    ASSERT_EQ(generate("room", seed4, "--seed 4").status, 0);
    EXPECT_NE(readFile(seed3), readFile(seed4));
}

TEST_F(GenerateCliTest, SizesOutsideTheGeneratorsRangeExitTwoAndWriteNothing) {
    const std::string segments = "--segments: expected " + std::to_string(kSpiralFewestSegments) +
                                 ".." + std::to_string(kSpiralMostSegments);
    // The width limits are whole millimetres, so they print without a decimal point.
    const std::string width = "--width-mm: expected " +
                              std::to_string(static_cast<int>(kSpiralNarrowestCorridorMm)) + ".." +
                              std::to_string(static_cast<int>(kSpiralWidestCorridorMm));
    const struct {
        std::string kind;
        std::string options;
        std::string message;
    } cases[] = {
        {"spiral", "--segments " + std::to_string(kSpiralFewestSegments - 1), segments},
        {"spiral", "--segments " + std::to_string(kSpiralMostSegments + 1), segments},
        {"spiral", "--segments -8", segments},
        {"spiral", "--width-mm " + std::to_string(kSpiralNarrowestCorridorMm - 0.5), width},
        {"spiral", "--width-mm " + std::to_string(kSpiralWidestCorridorMm + 0.5), width},
        {"spiral", "--width-mm 0", width},
        {"spiral", "--width-mm -1100", width},
        {"spiral", "--width-mm nan", width},
        {"spiral", "--style bricks", "--style: expected walls or cones, got \"bricks\""},
        // The corridor's width has the same bounds: a negative one turned it inside out, a
        // kilometre put the start in the exit, both written as if valid.
        {"corridor", "--width-mm " + std::to_string(kSpiralNarrowestCorridorMm - 0.5), width},
        {"corridor", "--width-mm " + std::to_string(kSpiralWidestCorridorMm + 0.5), width},
        {"corridor", "--width-mm 0", width},
        {"corridor", "--width-mm -1100", width},
        {"corridor", "--width-mm 1e6", width},
        {"corridor", "--width-mm nan", width},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.kind + " " + c.options);
        // A maze already at OUT stays as it was, and no temporary file is left beside it.
        const fs::path dir = fresh("refused");
        fs::create_directories(dir);
        const fs::path kept = dir / "kept.json";
        writeFile(kept, "the teacher's maze");
        const auto overwrite = generate(c.kind, kept, c.options);
        EXPECT_EQ(overwrite.status, 2);
        EXPECT_EQ(overwrite.err, "qnav-cli: error: " + c.message + "\n");
        EXPECT_EQ(overwrite.out, "");
        EXPECT_EQ(readFile(kept), "the teacher's maze");
        const fs::path absent = dir / "new.json";
        const auto create = generate(c.kind, absent, c.options);
        EXPECT_EQ(create.status, 2);
        EXPECT_EQ(create.err, overwrite.err);
        EXPECT_FALSE(fs::exists(absent));
        EXPECT_EQ(entriesIn(dir), 1u);
    }
}

}  // namespace
}  // namespace qnav
