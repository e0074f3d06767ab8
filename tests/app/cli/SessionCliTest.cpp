// Session files headless: `qnav-cli run --save-experiment` writes the experiment file the GUI
// writes, `qnav-cli replay` re-creates the run from it and writes what `run` wrote, byte for byte,
// at sizes past every thinning of the run's journal. The long sizes are in test_app_cli_long
// (label "slow", opt-in: `ctest -L slow`).
#include "tests/app/cli/CliProcess.h"

#include "core/formats/ExperimentFile.h"
#include "core/runner/RunJournal.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using testing::readFile;
using testing::writeFile;

constexpr char kSuiteTag[] = "sessioncli";

class SessionCliTest : public testing::CliProcessTest<kSuiteTag> {
  protected:
    /// `run` of `episodes` episodes on the spiral, saved; then `replay` of the file. Both output
    /// folders; the files must be the same bytes.
    struct Pair {
        fs::path run, replay, experiment;
    };
    static Pair runThenReplay(int episodes, const std::string& runOptions = "",
                              bool noStepsCsv = false, int timeLimitSeconds = 60) {
        const std::string extra = noStepsCsv ? " --no-steps-csv" : "";
        Pair pair{fresh("run"), fresh("replay"), fresh("experiment")};
        pair.experiment += ".json";
        const auto run =
            cli("run --maze spiral --seed 11 --episodes " + std::to_string(episodes) + " " +
                    runOptions + extra + " --out " + testing::shellQuoted(pair.run) +
                    " --save-experiment " + testing::shellQuoted(pair.experiment),
                "", timeLimitSeconds);
        EXPECT_EQ(run.status, 0) << run.err;
        const auto replay = cli("replay " + testing::shellQuoted(pair.experiment) + " " + extra +
                                    " --out " + testing::shellQuoted(pair.replay),
                                "", timeLimitSeconds);
        EXPECT_EQ(replay.status, 0) << replay.err;
        return pair;
    }
    static void expectSameFiles(const Pair& pair, bool withSteps = true) {
        for (const char* file : {"qtable.csv", "summary.json", "steps.csv"}) {
            if (!withSteps && std::string(file) == "steps.csv") {
                EXPECT_FALSE(fs::exists(pair.run / file));
                EXPECT_FALSE(fs::exists(pair.replay / file));
                continue;
            }
            ASSERT_GT(fs::file_size(pair.run / file), 0u) << file;
            EXPECT_TRUE(sameBytes(pair.run / file, pair.replay / file)) << file << " differs";
        }
    }
    /// Compared a piece at a time: a steps.csv of millions of steps is gigabytes.
    static bool sameBytes(const fs::path& a, const fs::path& b) {
        std::ifstream inA(a, std::ios::binary), inB(b, std::ios::binary);
        if (!inA || !inB || fs::file_size(a) != fs::file_size(b))
            return false;
        std::string pieceA(1 << 20, '\0'), pieceB(1 << 20, '\0');
        while (inA && inB) {
            inA.read(pieceA.data(), static_cast<std::streamsize>(pieceA.size()));
            inB.read(pieceB.data(), static_cast<std::streamsize>(pieceB.size()));
            if (inA.gcount() != inB.gcount() ||
                pieceA.compare(0, static_cast<std::size_t>(inA.gcount()), pieceB, 0,
                               static_cast<std::size_t>(inB.gcount())) != 0)
                return false;
        }
        return true;
    }
    static std::size_t totalSteps(const fs::path& dir) {
        return json::parse(readFile(dir / "summary.json"))["total_steps"].get<std::size_t>();
    }
};

TEST_F(SessionCliTest, ReplayWritesWhatRunWrote) {
    const Pair pair = runThenReplay(6);
    expectSameFiles(pair);
    EXPECT_GT(totalSteps(pair.run), 1000u);
    // The experiment file is the GUI's: it opens as one, with the run and the maze's file name.
    const auto experiment = loadExperimentFile(pair.experiment);
    ASSERT_TRUE(experiment.ok()) << experiment.errorText();
    ASSERT_TRUE(experiment->run.has_value());
    EXPECT_EQ(experiment->run->steps, totalSteps(pair.run));
    EXPECT_EQ(experiment->mazeFile, "spiral");
    EXPECT_EQ(json::parse(readFile(pair.run / "summary.json"))["maze"]["file"], "spiral");
}

TEST_F(SessionCliTest, NoStepsCsvLeavesOnlyStepsCsvOut) {
    const Pair with = runThenReplay(4);
    const Pair without = runThenReplay(4, "", /*noStepsCsv=*/true);
    expectSameFiles(without, /*withSteps=*/false);
    EXPECT_EQ(readFile(with.run / "qtable.csv"), readFile(without.run / "qtable.csv"));
    EXPECT_EQ(readFile(with.run / "summary.json"), readFile(without.run / "summary.json"));
    EXPECT_EQ(readFile(with.experiment), readFile(without.experiment));
}

TEST_F(SessionCliTest, AMillionStepsReplayToTheSameBytes) {
    // About 10^6 decisions: 244 checkpoints, no thinning yet; steps.csv about 300 MB.
    const Pair pair = runThenReplay(5000, "--steps 1000", false, 300);
    expectSameFiles(pair);
    EXPECT_GT(totalSteps(pair.run), 800'000u);
    fs::remove_all(pair.run);
    fs::remove_all(pair.replay);
}

// Past every thinning threshold: about 6.5 x 10^6 and 1.3 x 10^7 decisions (1024 checkpoints
// are passed at about 4.2 x 10^6). Opt-in (label "slow"): each takes minutes.
TEST_F(SessionCliTest, LongRunsPastTheJournalsThinningReplayToTheSameBytes) {
    if (!std::getenv("QNAV_SLOW_TESTS"))
        GTEST_SKIP() << "set QNAV_SLOW_TESTS=1 (ctest -L slow does) for runs of about "
                        "6.5 x 10^6 and 1.3 x 10^7 decisions";
    for (const int episodes : {25'000, 50'000}) {
        const Pair pair = runThenReplay(episodes, "--steps 1000", false, 3000);
        expectSameFiles(pair);
        EXPECT_GT(totalSteps(pair.run), episodes * 170u) << episodes;
        const auto experiment = loadExperimentFile(pair.experiment);
        ASSERT_TRUE(experiment.ok()) << experiment.errorText();
        EXPECT_GT(experiment->run->journal.checkpointSpacingSteps, RunJournal::kCheckpointSteps);
        fs::remove_all(pair.run);
        fs::remove_all(pair.replay);
    }
}

TEST_F(SessionCliTest, ABadExperimentIsRefusedWithItsPlace) {
    const Pair pair = runThenReplay(2);
    json file = json::parse(readFile(pair.experiment));
    const auto refusal = [&](const json& content, const std::string& expected) {
        const fs::path bad = fresh("bad");
        writeFile(bad, content.dump());
        const fs::path out = fresh("out");
        const auto replay =
            cli("replay " + testing::shellQuoted(bad) + " --out " + testing::shellQuoted(out));
        EXPECT_EQ(replay.status, 2) << replay.err;
        EXPECT_NE(replay.err.find(bad.string() + ": " + expected), std::string::npos) << replay.err;
        EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
    };
    json tooLong = file;
    tooLong["run"]["steps"] = 100'000'000'000ULL;  // a valid number no journal of it can reach
    refusal(tooLong, "/run/steps: ");
    json damaged = file;
    damaged["run"]["q_table"][0] = 123.0;
    refusal(damaged, "/run: the saved run does not replay");
    json noRun = file;
    noRun.erase("run");
    noRun["version"] = 1;
    refusal(noRun, "holds no run");
    const auto missing =
        cli("replay /nonexistent/run.json --out " + testing::shellQuoted(fresh("out")));
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("/nonexistent/run.json"), std::string::npos) << missing.err;
}

TEST_F(SessionCliTest, DevicesPipesReadOnlyTargetsAndDuplicatesAreRefused) {
    // Inputs: only regular files are read, at once (a FIFO would wait, /dev/zero never ends).
    const fs::path fifo = fresh("pipe").replace_extension(".json");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string notAFile =
        ": is a device, a pipe or a socket, not a file; only files are read";
    for (const std::string& input : {std::string("/dev/zero"), fifo.string()}) {
        SCOPED_TRACE(input);
        const fs::path out = fresh("out");
        auto r =
            cli("run --maze " + testing::shellQuoted(input) + " --out " + testing::shellQuoted(out),
                "", 10);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(input + notAFile), std::string::npos) << r.err;
        r = cli("run --maze spiral --config " + testing::shellQuoted(input) + " --out " +
                    testing::shellQuoted(out),
                "", 10);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(input + notAFile), std::string::npos) << r.err;
        r = cli("replay " + testing::shellQuoted(input) + " --out " + testing::shellQuoted(out), "",
                10);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(input + notAFile), std::string::npos) << r.err;
        r = cli("convert " + testing::shellQuoted(input) + " --format micromouse " +
                    testing::shellQuoted(fresh("m").replace_extension(".json")),
                "", 10);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(input + notAFile), std::string::npos) << r.err;
    }
    // A config that names a key twice is refused at its place, not read as its last value.
    const fs::path config = fresh("twice").replace_extension(".json");
    writeFile(config, R"({"eta": 0.5, "beta": 0.2, "eta": 0.9})");
    const auto twice = cli("run --maze spiral --config " + testing::shellQuoted(config) +
                           " --out " + testing::shellQuoted(fresh("out")));
    EXPECT_EQ(twice.status, 2);
    EXPECT_NE(
        twice.err.find(config.string() +
                       ": /eta: this key comes twice in its object; a file names each key once"),
        std::string::npos)
        << twice.err;
    // Outputs: a read-only file is not replaced by generate, convert or run --save-experiment.
    const fs::path kept = fresh("kept").replace_extension(".json");
    writeFile(kept, "the teacher's maze");
    fs::permissions(kept, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const std::string readOnly = kept.string() + ": is read-only, so it was not replaced";
    const fs::path micromouse = fresh("mm").replace_extension(".txt");
    writeFile(micromouse, "o---o\n|   |\no   o\n");
    for (const std::string& args :
         {"generate spiral " + testing::shellQuoted(kept),
          "convert " + testing::shellQuoted(micromouse) + " " + testing::shellQuoted(kept),
          "run --maze spiral --episodes 1 --save-experiment " + testing::shellQuoted(kept) +
              " --out " + testing::shellQuoted(fresh("out"))}) {
        SCOPED_TRACE(args);
        const auto r = cli(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find(readOnly), std::string::npos) << r.err;
        EXPECT_EQ(readFile(kept), "the teacher's maze");
    }
}

}  // namespace
}  // namespace qnav
