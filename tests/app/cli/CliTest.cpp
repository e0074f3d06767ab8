// qnav-cli as a user runs it: the output files of docs/cli.md, byte-identical reruns,
// thread-independent batches, and exit status 2 with a located message for every bad input.
#include "tests/app/cli/CliProcess.h"

#include "core/common/Rng.h"
#include "core/formats/QTableFiles.h"
#include "core/maze/MazeImporters.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include "tests/support/StepsCsvText.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kSpiral = std::string(QNAV_MAZE_DIR) + "/spiral.json";

std::size_t lineCount(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

std::string firstLine(const std::string& text) {
    return text.substr(0, text.find('\n'));
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

constexpr char kSuiteTag[] = "clitest";

class CliTest : public testing::CliProcessTest<kSuiteTag> {
  protected:
    static bool emptyOrAbsent(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }
};

using testing::CliResult;
using testing::lineColumnOf;
using testing::readFile;
using testing::writeFile;
std::string quoted(const std::string& text) {
    return testing::shellQuoted(text);
}

std::string expectedStepsHeader() {
    std::string header =
        "episode,step,t_episode,x_m,y_m,heading_deg,left_mm,right_mm,front_mm,state,action,"
        "collided,next_left_mm,next_right_mm,next_front_mm,next_state,sub_health,reward,tau,"
        "q_sa_before,q_sa_after,escaped";
    for (const char* state : {"123", "132", "213", "231", "312", "321"})
        for (const char* action : {"L", "R", "F"})
            header += std::string(",Q_") + state + "_" + action;
    return header;
}

TEST_F(CliTest, HelpExitsZero) {
    const auto help = cli("--help");
    EXPECT_EQ(help.status, 0) << help.err;
    EXPECT_NE(help.out.find("run"), std::string::npos);
    EXPECT_NE(help.out.find("batch"), std::string::npos);
    EXPECT_EQ(cli("run --help").status, 0);
    EXPECT_EQ(cli("batch --help").status, 0);
}

TEST_F(CliTest, RunWritesStepsQtableAndSummary) {
    const fs::path dir = fresh("run");
    const auto r = cli("run --maze " + quoted(kSpiral) + " --seed 7 --steps 300 --out " +
                       quoted(dir.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string steps = readFile(dir / "steps.csv");
    EXPECT_EQ(firstLine(steps), expectedStepsHeader());
    EXPECT_EQ(lineCount(steps), 301u);  // seed 7 does not escape within 300 steps

    const std::string qtable = readFile(dir / "qtable.csv");
    EXPECT_EQ(firstLine(qtable), "state,L,R,F");
    EXPECT_EQ(lineCount(qtable), 7u);

    const json summary = json::parse(readFile(dir / "summary.json"));
    for (const char* key :
         {"params", "seed", "maze", "escaped", "steps_to_exit", "collisions", "backward_moves"})
        EXPECT_TRUE(summary.contains(key)) << key;
    EXPECT_EQ(summary.at("seed"), 7);
    EXPECT_EQ(summary.at("params").at("max_steps"), 300);
    EXPECT_EQ(summary.at("params").at("seed"), 7);
    EXPECT_EQ(summary.at("params").at("eta"), 0.5);
    EXPECT_EQ(summary.at("maze").at("file"), kSpiral);
    EXPECT_EQ(summary.at("escaped"), json::array({false}));
    EXPECT_EQ(summary.at("steps_to_exit"), json::array({nullptr}));
    ASSERT_EQ(summary.at("collisions").size(), 1u);
    ASSERT_EQ(summary.at("backward_moves").size(), 1u);
    EXPECT_TRUE(summary.at("collisions")[0].is_number_integer());

    // Nothing else in the directory (no temporaries).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3);

    // The same bytes as the library produces in this process.
    SimulationParams params;
    params.seed = 7;
    params.maxSteps = 300;
    Simulation simulation(*loadMazeFile(kSpiral).value, params);
    simulation.runAll();
    EXPECT_EQ(steps, testing::stepsCsvOf(simulation));
    EXPECT_EQ(qtable, qTableCsv(simulation.qTable(), simulation.encoder()));
    EXPECT_EQ(summary.at("backward_moves")[0], simulation.history().episodes()[0].backwardMoves);
}

TEST_F(CliTest, RunningTwiceGivesIdenticalBytes) {
    const fs::path a = fresh("twice-a"), b = fresh("twice-b");
    const std::string args = "run --maze " + quoted(kSpiral) + " --seed 7 --steps 300 --out ";
    ASSERT_EQ(cli(args + quoted(a.string())).status, 0);
    ASSERT_EQ(cli(args + quoted(b.string())).status, 0);
    for (const char* file : {"steps.csv", "qtable.csv", "summary.json"}) {
        const std::string first = readFile(a / file);
        EXPECT_FALSE(first.empty()) << file;
        EXPECT_EQ(first, readFile(b / file)) << file;
    }
    // A different seed gives a different run.
    const fs::path c = fresh("twice-c");
    ASSERT_EQ(
        cli("run --maze " + quoted(kSpiral) + " --seed 8 --steps 300 --out " + quoted(c.string()))
            .status,
        0);
    EXPECT_NE(readFile(a / "steps.csv"), readFile(c / "steps.csv"));
}

TEST_F(CliTest, BatchIsTheSameForOneAndTwoThreads) {
    const fs::path one = fresh("batch-1"), two = fresh("batch-2");
    const std::string args = "batch --maze " + quoted(kSpiral) + " --seeds 1..6 --steps 400";
    const auto r1 = cli(args + " --threads 1 --out " + quoted(one.string()));
    const auto r2 = cli(args + " --threads 2 --out " + quoted(two.string()));
    ASSERT_EQ(r1.status, 0) << r1.err;
    ASSERT_EQ(r2.status, 0) << r2.err;
    const std::string runs = readFile(one / "runs.csv");
    EXPECT_EQ(runs, readFile(two / "runs.csv"));
    EXPECT_EQ(readFile(one / "summary.json"), readFile(two / "summary.json"));
    EXPECT_EQ(lineCount(runs), 7u);
    EXPECT_TRUE(startsWith(runs, "seed,escaped,steps_to_exit,steps,"));
    const json summary = json::parse(readFile(one / "summary.json"));
    for (const char* key : {"params", "seed", "maze", "runs", "escape_rate", "median_steps_to_exit",
                            "escaped", "steps_to_exit", "collisions", "backward_moves"})
        EXPECT_TRUE(summary.contains(key)) << key;
    EXPECT_EQ(summary.at("runs"), 6);
}

/// A small valid maze whose text the hostile cases start from.
const std::string kValidMaze = R"({
  "format": "qnav-maze", "version": 1, "name": "valid",
  "walls": [ { "from": [-1.0, -1.0], "to": [-1.0, 2.0] } ],
  "start": { "position": [0.0, 0.0], "heading_deg": 90 },
  "exit":  { "min": [2.0, 2.0], "max": [3.0, 3.0] }
}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

struct Hostile {
    std::string name;
    std::string bytes;
    std::string place;  ///< the exact place, or "line " when only the kind is known
};

std::vector<Hostile> hostileMazes() {
    std::vector<Hostile> cases;
    cases.push_back({"empty", "", "line 1, column 1"});
    cases.push_back({"truncated", kValidMaze.substr(0, kValidMaze.size() / 2), "line "});
    const std::string nan = replaced(kValidMaze, "[0.0, 0.0]", "[NaN, 0.0]");
    cases.push_back({"nan", nan, lineColumnOf(nan, nan.find("NaN"))});
    const std::string overflow = replaced(kValidMaze, "[3.0, 3.0]", "[1e400, 3.0]");
    cases.push_back({"overflow", overflow, lineColumnOf(overflow, overflow.find("1e400"))});
    cases.push_back({"deep", std::string(100000, '['), "line 1, column 65"});
    Rng rng(4242);
    std::string junk(3000, '\0');
    for (char& c : junk)
        c = static_cast<char>(rng.uniformIndex(256));
    junk[1500] = '\0';
    cases.push_back({"junk", junk, "line "});
    std::string utf16Bom = "\xFF\xFE", utf16 = "";
    for (char c : kValidMaze) {
        utf16Bom += c;
        utf16Bom += '\0';
        utf16 += c;
        utf16 += '\0';
    }
    cases.push_back({"utf16-bom", utf16Bom, "line 1, column 1"});
    cases.push_back({"utf16", utf16, "line 1, column 2"});
    cases.push_back({"start-in-wall",
                     replaced(kValidMaze, "[-1.0, -1.0], \"to\": [-1.0, 2.0]",
                              "[-1.0, 0.05], \"to\": [1.0, 0.05]"),
                     "/start/position"});
    cases.push_back(
        {"absurd", replaced(kValidMaze, "[0.0, 0.0]", "[1e7, 0.0]"), "/start/position/0"});
    cases.push_back({"zero-wall", replaced(kValidMaze, "[-1.0, 2.0]", "[-1.0, -1.0]"), "/walls/0"});
    cases.push_back(
        {"no-start",
         replaced(kValidMaze, "\"start\": { \"position\": [0.0, 0.0], \"heading_deg\": 90 },", ""),
         "/start"});
    cases.push_back(
        {"version", replaced(kValidMaze, "\"version\": 1", "\"version\": 2"), "/version"});
    return cases;
}

TEST_F(CliTest, HostileMazesExitTwoNamingFileAndPlace) {
    for (const auto& hostile : hostileMazes()) {
        SCOPED_TRACE(hostile.name);
        const fs::path file = root_ / (hostile.name + ".json");
        writeFile(file, hostile.bytes);
        const fs::path out = fresh("hostile-" + hostile.name);
        for (const std::string command : {"run", "batch"}) {
            const std::string extra = command == "batch" ? " --seeds 1..2" : " --seed 1";
            const auto r = cli(command + " --maze " + quoted(file.string()) + extra +
                               " --steps 20 --out " + quoted(out.string()));
            EXPECT_EQ(r.status, 2) << r.err;
            const std::string expected = "qnav-cli: error: " + file.string() + ": " + hostile.place;
            EXPECT_TRUE(startsWith(r.err, expected))
                << "expected: " << expected << "\nstderr:   " << r.err;
            // No output at all, not even a partial file.
            EXPECT_TRUE(emptyOrAbsent(out)) << out;
        }
        const auto v = cli("validate " + quoted(file.string()));
        EXPECT_EQ(v.status, 2);
        EXPECT_TRUE(startsWith(v.err, "qnav-cli: error: " + file.string() + ": " + hostile.place))
            << v.err;
    }
}

TEST_F(CliTest, ABadMazeLeavesExistingOutputUntouched) {
    const fs::path out = fresh("keep");
    fs::create_directories(out);
    writeFile(out / "steps.csv", "old steps");
    const fs::path file = root_ / "keep-bad.json";
    writeFile(file, "{\"format\": \"qnav-maze\",");
    const auto r = cli("run --maze " + quoted(file.string()) + " --out " + quoted(out.string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(readFile(out / "steps.csv"), "old steps");
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

TEST_F(CliTest, BadParametersExitTwo) {
    const struct {
        const char* args;
        const char* mentions;
    } cases[] = {
        {"--set eta=0", "eta"},
        {"--set eta=1.5", "eta"},
        {"--set beta=-0.1", "beta"},
        {"--set tau0=0", "tau0"},
        {"--set protect_mm=-5", "protect_mm"},
        {"--set foo=1", "foo"},
        {"--set eta", "key=value"},
        {"--set =0.5", "key=value"},
        {"--set eta=abc", "eta"},
        {"--set sonar_rays=99", "sonar_rays"},
        {"--set tau_min=2", "tau_min"},
        {"--steps 0", "max_steps"},
        {"--preset no-such-preset", "no-such-preset"},
        {"--config /no/such/config.json", "config.json"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.args);
        const fs::path out = fresh("params");
        const auto r =
            cli("run --maze " + quoted(kSpiral) + " " + c.args + " --out " + quoted(out.string()));
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "qnav-cli: error:")) << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
        EXPECT_TRUE(emptyOrAbsent(out));
    }
}

TEST_F(CliTest, HostileConfigFilesExitTwoNamingFileAndPlace) {
    const struct {
        const char* text;
        const char* place;
    } cases[] = {
        {"{\"eta\":\n 1e400}", ": line 2, column 2: invalid JSON: number overflow"},
        {"{\"eta\": 7}", ": /eta: value 7 is outside (0, 1]"},
        {"{\"preset\": 1}", ": /preset: expected a preset name"},
        {"{\"rewards\": {\"health\": {\"123\": [1, 2]}}}", ": /rewards/health/123: expected"},
        {"[1,", ": line 1, column 4: invalid JSON"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.text);
        const fs::path config = fresh("config") += ".json";
        writeFile(config, c.text);
        const fs::path out = fresh("out");
        const auto r = cli("run --maze " + quoted(kSpiral) + " --config " +
                           quoted(config.string()) + " --out " + quoted(out.string()));
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(firstLine(r.err).rfind("qnav-cli: error: " + config.string() + c.place, 0), 0u)
            << r.err;
        EXPECT_TRUE(emptyOrAbsent(out));
    }
}

TEST_F(CliTest, UsageErrorsExitTwo) {
    const fs::path out = fresh("usage");
    const std::string o = " --out " + quoted(out.string());
    const struct {
        std::string args;
        std::string mentions;
    } cases[] = {
        {"run" + o, "--maze"},
        {"run --maze " + quoted(kSpiral), "--out"},
        {"run --maze /no/such/maze.json" + o, "/no/such/maze.json"},
        {"run --maze " + quoted(QNAV_MAZE_DIR) + o, QNAV_MAZE_DIR},
        {"batch --maze " + quoted(kSpiral) + o, "--seeds"},
        {"batch --maze " + quoted(kSpiral) + " --seeds 6..1" + o, "--seeds"},
        {"batch --maze " + quoted(kSpiral) + " --seeds x..2" + o, "--seeds"},
        {"fly" + o, ""},
        {"", ""},
        {"run --maze " + quoted(kSpiral) + " --seed -3" + o, ""},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.args);
        const auto r = cli(c.args);
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "qnav-cli: error:")) << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
        EXPECT_TRUE(emptyOrAbsent(out));
    }
}

TEST_F(CliTest, ValidateAcceptsEveryBundledMaze) {
    std::string files;
    for (const auto& entry : fs::directory_iterator(QNAV_MAZE_DIR))
        if (entry.path().extension() == ".json")
            files += " " + quoted(entry.path().string());
    const auto r = cli("validate" + files);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("spiral.json: ok"), std::string::npos) << r.out;
}

TEST_F(CliTest, ABareNameIsABundledMazeUnlessAFileHasThatName) {
    // --maze spiral and --maze spiral.json are mazes/spiral.json: the same bytes as its path.
    const fs::path byPath = fresh("by-path");
    ASSERT_EQ(cli("run --maze " + quoted(kSpiral) + " --seed 5 --steps 120 --out " +
                  quoted(byPath.string()))
                  .status,
              0);
    const fs::path scratch = fresh("cwd");
    fs::create_directories(scratch);
    const std::string inScratch = "cd " + quoted(scratch.string()) + " &&";
    for (const char* name : {"spiral", "spiral.json"}) {
        SCOPED_TRACE(name);
        const fs::path byName = fresh("by-name");
        const auto r = cli(std::string("run --maze ") + name + " --seed 5 --steps 120 --out " +
                               quoted(byName.string()),
                           inScratch);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(readFile(byName / "steps.csv"), readFile(byPath / "steps.csv"));
        EXPECT_EQ(json::parse(readFile(byName / "summary.json"))["maze"]["file"], name);
    }
    // A file of that name in the working folder is what it names (relative paths keep working).
    writeFile(scratch / "spiral", readFile(fs::path(QNAV_MAZE_DIR) / "open-room.json"));
    const fs::path local = fresh("local");
    ASSERT_EQ(
        cli("run --maze spiral --seed 5 --steps 120 --out " + quoted(local.string()), inScratch)
            .status,
        0);
    EXPECT_EQ(json::parse(readFile(local / "summary.json"))["maze"]["name"],
              loadMazeFile(fs::path(QNAV_MAZE_DIR) / "open-room.json").value->name);
    // A name that is neither says so and lists the bundled mazes.
    const auto unknown = cli("run --maze spirale --out " + quoted(fresh("x").string()), inScratch);
    EXPECT_EQ(unknown.status, 2);
    EXPECT_TRUE(startsWith(unknown.err,
                           "qnav-cli: error: spirale: no such file, nor a bundled maze of that "
                           "name (bundled: corridor-turns, field-test, long-spiral, open-room, "
                           "spiral, tight-spiral)"))
        << unknown.err;
}

// ---- convert ---------------------------------------------------------------------------------

/// The repository's fixtures (tests/data/README.md).
const fs::path kTestData = QNAV_TEST_DATA_DIR;
const fs::path kMicromouseSamples = kTestData / "micromouse";

/// A small ARIA map: a 6 x 4 m room, the robot at its left, the goal at its right.
const std::string kAriaRoom =
    "2D-Map\n"
    "NumLines: 4\n"
    "Cairn: RobotHome 500 1000 0 \"\" ICON \"home\"\n"
    "Cairn: Goal 5000 2000 0 \"\" ICON \"exit\"\n"
    "LINES\n"
    "0 0 6000 0\n"
    "6000 0 6000 4000\n"
    "6000 4000 0 4000\n"
    "0 4000 0 0\n"
    "DATA\n";

TEST_F(CliTest, ConvertsEveryFixtureToAMazeThatValidates) {
    int converted = 0;
    for (const auto& entry : fs::directory_iterator(kMicromouseSamples)) {
        if (entry.path().extension() != ".txt")
            continue;  // the text mazes only: the .maz and .map fixtures are below
        SCOPED_TRACE(entry.path().filename().string());
        const fs::path out = fresh(entry.path().stem().string()).replace_extension(".json");
        const auto c = cli("convert " + quoted(entry.path().string()) + " " + quoted(out.string()));
        ASSERT_EQ(c.status, 0) << c.err;
        EXPECT_TRUE(startsWith(c.out, "qnav-cli convert: wrote " + out.string())) << c.out;
        const auto v = cli("validate " + quoted(out.string()));
        EXPECT_EQ(v.status, 0) << v.err;
        EXPECT_NE(v.out.find(out.string() + ": ok ("), std::string::npos) << v.out;
        // The file holds the maze the importer gives in this process (whose walls the importer
        // tests compare edge by edge with the source).
        const auto saved = loadMazeFile(out);
        const auto direct = importMazeFile(entry.path(), {});
        ASSERT_TRUE(saved.ok());
        ASSERT_TRUE(direct.ok());
        EXPECT_EQ(*saved.value, *direct.value);
        ++converted;
    }
    EXPECT_EQ(converted, 6);
    // The .maz and ARIA fixtures, at their default cell size and scale.
    for (const fs::path& file : {kTestData / "maz" / "competition-16x16.maz",
                                 kTestData / "aria" / "room-with-inner-wall.map"}) {
        SCOPED_TRACE(file.filename().string());
        const fs::path out = fresh(file.stem().string()).replace_extension(".json");
        ASSERT_EQ(cli("convert " + quoted(file.string()) + " " + quoted(out.string())).status, 0);
        const auto v = cli("validate " + quoted(out.string()));
        EXPECT_EQ(v.status, 0) << v.err;
        EXPECT_EQ(*loadMazeFile(out).value, *importMazeFile(file, {}).value);
    }
}

TEST_F(CliTest, ConvertReadsMazAndAriaWithTheirSizeOptions) {
    // A .maz of one wall east of the start cell, both sides recorded, 1 m cells.
    std::string maz(256, '\0');
    maz[0] = 2;   // cell (0, 0): east
    maz[16] = 8;  // cell (1, 0): west
    const fs::path mazFile = root_ / "one-wall.maz";
    writeFile(mazFile, maz);
    const fs::path mazOut = fresh("maz").replace_extension(".json");
    const auto m = cli("convert " + quoted(mazFile.string()) + " " + quoted(mazOut.string()) +
                       " --cell-mm 1000");
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(cli("validate " + quoted(mazOut.string())).status, 0);
    const auto mazMaze = loadMazeFile(mazOut);
    ASSERT_TRUE(mazMaze.ok());
    ASSERT_EQ(mazMaze.value->walls.size(), 1u);
    EXPECT_EQ(mazMaze.value->walls[0], (Wall{{1.0, 0.0}, {1.0, 1.0}}));
    EXPECT_EQ(mazMaze.value->start.positionM, Vec2(0.5, 0.5));

    const fs::path mapFile = root_ / "room.map";
    writeFile(mapFile, kAriaRoom);
    const fs::path mapOut = fresh("aria").replace_extension(".json");
    const auto a =
        cli("convert " + quoted(mapFile.string()) + " " + quoted(mapOut.string()) + " --scale 2");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(cli("validate " + quoted(mapOut.string())).status, 0);
    const auto ariaMaze = loadMazeFile(mapOut);
    ASSERT_TRUE(ariaMaze.ok());
    EXPECT_EQ(ariaMaze.value->walls[0], (Wall{{0.0, 0.0}, {12.0, 0.0}}));
    EXPECT_EQ(ariaMaze.value->start.positionM, Vec2(1.0, 2.0));

    // --format overrides the extension; a QNav file is re-saved as it is.
    const fs::path odd = root_ / "competition.dat";
    writeFile(odd, readFile(kMicromouseSamples / "competition-16x16.txt"));
    const fs::path oddOut = fresh("odd").replace_extension(".json");
    EXPECT_EQ(cli("convert " + quoted(odd.string()) + " " + quoted(oddOut.string()) +
                  " --format micromouse")
                  .status,
              0);
    const fs::path resaved = fresh("resaved").replace_extension(".json");
    ASSERT_EQ(cli("convert " + quoted(kSpiral) + " " + quoted(resaved.string())).status, 0);
    EXPECT_EQ(*loadMazeFile(resaved).value, *loadMazeFile(kSpiral).value);
}

TEST_F(CliTest, ConvertBadInputExitsTwoNamingFileAndPlace) {
    const fs::path junkText = root_ / "junk.txt";
    writeFile(junkText, "o---o\n| x |\no---o\n");
    const fs::path shortMaz = root_ / "short.maz";
    writeFile(shortMaz, std::string(100, '\x0F'));
    const fs::path noGoal = root_ / "no-goal.map";
    writeFile(noGoal, "2D-Map\nLINES\n0 0 1000 0\n");
    const fs::path badMap = root_ / "bad.map";
    writeFile(badMap, "2D-Map\nCairn: Goal 0 0 0\nLINES\n0 0 1e400 0\n");
    const fs::path unknown = root_ / "maze.png";
    writeFile(unknown, "png");
    const std::string sample = (kMicromouseSamples / "competition-16x16.txt").string();
    const struct {
        std::string args;
        std::string stderrStart;
    } cases[] = {
        {quoted(junkText.string()), junkText.string() + ": line 2, column 3: "},
        {quoted(shortMaz.string()), shortMaz.string() + ": byte offset 100: "},
        {quoted(noGoal.string()), noGoal.string() + ": the map has no goal"},
        {quoted(badMap.string()), badMap.string() + ": line 4, column 5: "},
        {quoted(unknown.string()), unknown.string() + ": cannot tell the format"},
        {quoted(sample) + " --cell-mm 180", sample + ": /start/position: "},
        {quoted(sample) + " --cell-mm 0", "--cell-mm"},
        {quoted(sample) + " --scale 2", "--scale"},
        {quoted(sample) + " --format png", "--format"},
        {"/no/such/maze.txt", "/no/such/maze.txt: no such file"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.args);
        const fs::path out = fresh("convert-bad").replace_extension(".json");
        const auto r = cli("convert " + c.args + " " + quoted(out.string()));
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "qnav-cli: error: " + c.stderrStart)) << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
    // A missing OUT is a usage error; converting a text maze onto itself would destroy it.
    EXPECT_EQ(cli("convert " + quoted(sample)).status, 2);
    const fs::path source = root_ / "keep.txt";
    writeFile(source, readFile(sample));
    const auto onto = cli("convert " + quoted(source.string()) + " " + quoted(source.string()));
    EXPECT_EQ(onto.status, 2);
    EXPECT_EQ(readFile(source), readFile(sample));
}

}  // namespace
}  // namespace qnav
