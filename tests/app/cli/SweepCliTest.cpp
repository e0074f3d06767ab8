// qnav-cli sweep and merge as a user runs them: the same bytes however the sweep was run (whole,
// on any number of threads, in shards merged, killed with SIGKILL and resumed, with a cut journal
// line), and exit status 2 with a message naming the option for every bad input, before any work.
#include "tests/app/cli/CliProcess.h"

#include "core/experiments/SweepJournal.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::readFile;
using testing::writeFile;

std::string quoted(const std::string& text) {
    return testing::shellQuoted(text);
}

const std::string kSpiral = std::string(QNAV_MAZE_DIR) + "/spiral.json";
/// A small sweep: 2 x 2 cells x 30 seeds, 120 runs of at most 200 steps (about a second).
const std::vector<std::string> kSweepArgs = {
    "--maze",         kSpiral,   "--grid", "eta=0.3,0.7", "--grid",
    "beta=0:0.6:0.6", "--seeds", "1..30",  "--steps",     "200"};
constexpr std::size_t kSweepUnits = 120;

std::string sweepArgs() {
    std::string args;
    for (const auto& arg : kSweepArgs)
        args += " " + quoted(arg);
    return args;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

/// Every output file of a sweep folder but the journal (whose lines come in the order the
/// threads finished), by name.
std::map<std::string, std::string> outputsOf(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().filename() != "journal.csv")
            files[entry.path().filename().string()] = readFile(entry.path());
    return files;
}

void expectSameOutputs(const fs::path& expected, const fs::path& actual) {
    const auto a = outputsOf(expected), b = outputsOf(actual);
    std::vector<std::string> namesA, namesB;
    for (const auto& [name, bytes] : a)
        namesA.push_back(name);
    for (const auto& [name, bytes] : b)
        namesB.push_back(name);
    ASSERT_EQ(namesA, namesB) << actual;
    for (const auto& [name, bytes] : a)
        EXPECT_TRUE(bytes == b.at(name))
            << name << " differs between " << expected << " and " << actual;
}

std::size_t journalLines(const fs::path& dir) {
    const std::string text = readFile(dir / "journal.csv");
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

constexpr char kSuiteTag[] = "sweepclitest";

class SweepCliTest : public testing::CliProcessTest<kSuiteTag> {
  protected:
    /// The sweep run whole on two threads, once for the suite: what every other way must equal.
    static const fs::path& reference() {
        static const fs::path dir = [] {
            const fs::path out = fresh("reference");
            const auto r =
                cli("sweep" + sweepArgs() + " --threads 2 --out " + quoted(out.string()));
            EXPECT_EQ(r.status, 0) << r.err;
            return out;
        }();
        return dir;
    }

    /// Starts `qnav-cli sweep ARGS` and kills it with SIGKILL once its journal holds at least
    /// `lines` lines (or when it ends first). True when it was killed.
    static bool killWhenJournalHas(const std::vector<std::string>& args, const fs::path& dir,
                                   std::size_t lines) {
        const pid_t child = ::fork();
        if (child == 0) {
            const int devNull = ::open("/dev/null", O_WRONLY);
            ::dup2(devNull, STDOUT_FILENO);
            ::dup2(devNull, STDERR_FILENO);
            std::vector<char*> argv;
            static std::string program = QNAV_CLI_PATH;
            argv.push_back(program.data());
            std::vector<std::string> copy = args;
            for (auto& arg : copy)
                argv.push_back(arg.data());
            argv.push_back(nullptr);
            ::execv(program.c_str(), argv.data());
            ::_exit(127);
        }
        const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        int status = 0;
        while (journalLines(dir) < lines && std::chrono::steady_clock::now() < giveUp) {
            if (::waitpid(child, &status, WNOHANG) == child)
                return false;  // it finished before reaching the moment
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ::kill(child, SIGKILL);
        ::waitpid(child, &status, 0);
        return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    }
};

TEST_F(SweepCliTest, WritesTheRowsCellsSummaryAndHeatMaps) {
    const fs::path dir = reference();
    const std::string rows = readFile(dir / "sweep.csv");
    EXPECT_TRUE(startsWith(rows, "eta,beta,seed,escaped,steps_to_exit,")) << rows.substr(0, 80);
    EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 1 + kSweepUnits);
    EXPECT_NE(rows.find("\n0.7,0.6,30,"), std::string::npos);
    const std::string cells = readFile(dir / "cells.csv");
    EXPECT_EQ(std::count(cells.begin(), cells.end(), '\n'), 1 + 4);
    const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
    EXPECT_EQ(summary.at("runs"), kSweepUnits);
    EXPECT_EQ(summary.at("cells").size(), 4u);
    EXPECT_EQ(summary.at("grid").at(1).at("values"), nlohmann::json::array({"0", "0.6"}));
    EXPECT_EQ(journalLines(dir), kSweepUnits);
#ifdef QNAV_FIGURE_COMMANDS
    for (const char* name : {"heatmap_escape_rate.png", "heatmap_escape_rate.svg",
                             "heatmap_median_steps.png", "heatmap_median_steps.svg"})
        EXPECT_GT(fs::file_size(dir / name), 1000u) << name;
#endif
}

TEST_F(SweepCliTest, TheThreadCountDoesNotChangeTheBytes) {
    const fs::path one = fresh("one-thread");
    const auto r = cli("sweep" + sweepArgs() + " --threads 1 --out " + quoted(one.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    expectSameOutputs(reference(), one);
    // Its stdout names the files and the best cell.
    EXPECT_TRUE(startsWith(r.out, "qnav-cli sweep: 4 cells x 30 seeds; best cell eta=")) << r.out;
}

TEST_F(SweepCliTest, ProgressGoesToStderrWithAnEtaWhenAskedFor) {
    // stderr is a file here, so without --progress no progress is shown (Qt may warn there).
    const fs::path quiet = fresh("quiet");
    const auto plain = cli("sweep" + sweepArgs() + " --out " + quoted(quiet.string()));
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.err.find("sweep ["), std::string::npos) << plain.err;
    const fs::path dir = fresh("progress");
    const auto r = cli("sweep" + sweepArgs() + " --progress --out " + quoted(dir.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    // The first line before any run is done, the last when all are; stdout is as without.
    EXPECT_TRUE(
        startsWith(r.err, "sweep [..............................] 0/120   0%  0 s, ETA ...\n"))
        << r.err;
    const std::size_t lastAt = r.err.find("sweep [##############################] 120/120");
    ASSERT_NE(lastAt, std::string::npos) << r.err;
    const std::string last = r.err.substr(lastAt, r.err.find('\n', lastAt) + 1 - lastAt);
    EXPECT_TRUE(startsWith(last, "sweep [##############################] 120/120 100%  ")) << last;
    EXPECT_NE(last.find(" s, done\n"), std::string::npos) << last;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_TRUE(startsWith(r.out, "qnav-cli sweep: 4 cells x 30 seeds; best cell")) << r.out;
    expectSameOutputs(quiet, dir);
    // Resumed with nothing left to do, there is no progress to show.
    const auto again = cli("sweep --resume " + quoted(dir.string()) + " --progress");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(startsWith(again.err, "sweep [##############################] 120/120 100%"))
        << again.err;
}

TEST_F(SweepCliTest, ShardsMergedGiveTheBytesOfTheWholeSweep) {
    std::vector<fs::path> shards;
    for (int k = 1; k <= 3; ++k) {
        shards.push_back(fresh("shard" + std::to_string(k)));
        const auto r = cli("sweep" + sweepArgs() + " --shard " + std::to_string(k) +
                           "/3 --threads 1 --out " + quoted(shards.back().string()));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(journalLines(shards.back()), kSweepUnits / 3);
        EXPECT_FALSE(fs::exists(shards.back() / "sweep.csv"));  // a part alone is no result
    }
    const fs::path merged = fresh("merged");
    // Any order of the shards.
    const auto r = cli("merge --out " + quoted(merged.string()) + " " + quoted(shards[2].string()) +
                       " " + quoted(shards[0].string()) + " " + quoted(shards[1].string()));
    ASSERT_EQ(r.status, 0) << r.err;
    expectSameOutputs(reference(), merged);
    // The merged folder is a finished sweep: resuming it runs nothing and changes nothing.
    const auto again = cli("sweep --resume " + quoted(merged.string()));
    ASSERT_EQ(again.status, 0) << again.err;
    expectSameOutputs(reference(), merged);
    EXPECT_EQ(journalLines(merged), kSweepUnits);

    // Missing, doubled, unfinished and foreign shards are refused, naming them.
    const auto missing = cli("merge --out " + quoted(fresh("m1").string()) + " " +
                             quoted(shards[0].string()) + " " + quoted(shards[1].string()));
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, "qnav-cli: error: merge: shard 3/3 missing\n");
    const auto doubled = cli("merge --out " + quoted(fresh("m2").string()) + " " +
                             quoted(shards[0].string()) + " " + quoted(shards[0].string()));
    EXPECT_EQ(doubled.status, 2);
    EXPECT_NE(doubled.err.find("are both shard 1/3"), std::string::npos) << doubled.err;
    const fs::path other = fresh("other-sweep");
    ASSERT_EQ(cli("sweep --maze " + quoted(kSpiral) +
                  " --grid eta=0.3,0.7 --grid beta=0:0.6:0.6 --seeds 1..31 --steps 200 "
                  "--shard 3/3 --out " +
                  quoted(other.string()))
                  .status,
              0);
    const auto foreign =
        cli("merge --out " + quoted(fresh("m3").string()) + " " + quoted(shards[0].string()) + " " +
            quoted(shards[1].string()) + " " + quoted(other.string()));
    EXPECT_EQ(foreign.status, 2);
    EXPECT_TRUE(startsWith(foreign.err,
                           "qnav-cli: error: " + other.string() + ": a shard of another sweep"))
        << foreign.err;
    const fs::path cut = fresh("cut-shard");
    fs::copy(shards[2], cut);
    const std::string journal = readFile(cut / "journal.csv");
    writeFile(cut / "journal.csv", journal.substr(0, journal.size() - 5));
    const auto unfinished =
        cli("merge --out " + quoted(fresh("m4").string()) + " " + quoted(shards[0].string()) + " " +
            quoted(shards[1].string()) + " " + quoted(cut.string()));
    EXPECT_EQ(unfinished.status, 2);
    EXPECT_NE(unfinished.err.find("is unfinished (39 of 40 runs)"), std::string::npos)
        << unfinished.err;
}

TEST_F(SweepCliTest, KilledAtRandomMomentsAndResumedGivesTheSameBytes) {
    const fs::path dir = fresh("killed");
    std::vector<std::string> first = {"sweep"};
    first.insert(first.end(), kSweepArgs.begin(), kSweepArgs.end());
    for (const char* arg : {"--threads", "2", "--out"})
        first.push_back(arg);
    first.push_back(dir.string());
    const std::vector<std::string> resume = {"sweep", "--resume", dir.string(), "--threads", "2"};
    // The moments, as counts of finished runs, drawn from a fixed seed so that a failure
    // reproduces; each kill comes later than the last.
    std::mt19937 random(13);
    std::size_t moment = 0;
    int kills = 0;
    for (int attempt = 0; attempt < 3; ++attempt) {
        moment = std::uniform_int_distribution<std::size_t>(moment + 1,
                                                            moment + kSweepUnits / 4)(random);
        SCOPED_TRACE("kill after " + std::to_string(moment) + " runs");
        kills += killWhenJournalHas(attempt == 0 ? first : resume, dir, moment) ? 1 : 0;
        EXPECT_FALSE(fs::exists(dir / "sweep.csv"));
    }
    EXPECT_EQ(kills, 3);
    const auto r = cli("sweep --resume " + quoted(dir.string()) + " --threads 2");
    ASSERT_EQ(r.status, 0) << r.err;
    expectSameOutputs(reference(), dir);
    // No unit was run twice: the journal holds each once (a kill between a run's end and its
    // line may cost that one run, never a duplicate of a finished one).
    EXPECT_EQ(journalLines(dir), kSweepUnits);
    EXPECT_EQ(readSweepJournal(dir / "journal.csv", kSweepUnits).size(), kSweepUnits);
}

TEST_F(SweepCliTest, ACutOrDamagedJournalLineIsRedoneNotTrusted) {
    const fs::path dir = fresh("cut");
    fs::copy(reference(), dir);
    for (const char* name : {"sweep.csv", "cells.csv", "summary.json"})
        fs::remove(dir / name);
    std::string journal = readFile(dir / "journal.csv");
    // Damage one line in the middle (a digit of its outcome) and cut the last one short, as
    // a process killed while writing it leaves it.
    const std::size_t middle = journal.find('\n', journal.size() / 2) + 1;
    const std::size_t digit = journal.find(':', middle) + 1;
    journal[digit] = journal[digit] == '9' ? '8' : '9';
    journal.resize(journal.size() - 20);
    writeFile(dir / "journal.csv", journal);
    EXPECT_EQ(readSweepJournal(dir / "journal.csv", kSweepUnits).size(), kSweepUnits - 2);
    const auto r = cli("sweep --resume " + quoted(dir.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    expectSameOutputs(reference(), dir);
    // The two runs were done again and journaled whole.
    EXPECT_EQ(readSweepJournal(dir / "journal.csv", kSweepUnits).size(), kSweepUnits);
}

TEST_F(SweepCliTest, BadInputExitsTwoNamingTheOptionBeforeAnyWork) {
    struct Case {
        std::string args;
        std::string message;  ///< what stderr starts with, after "qnav-cli: error: "
    };
    const std::string maze = " --maze " + quoted(kSpiral);
    const std::vector<Case> cases = {
        {maze + " --grid eta --seeds 1..2", "--grid eta: expected KEY=A:B:STEP"},
        {maze + " --grid speed=1,2 --seeds 1..2", "--grid speed=1,2: unknown parameter \"speed\""},
        {maze + " --grid eta=0.1,fast", "--grid eta=0.1,fast: eta: "},
        {maze + " --grid eta=0.9:0.1:0.2", "--grid eta=0.9:0.1:0.2: eta: the range 0.9:0.1 is"},
        {maze + " --grid eta=0.1:0.9:0", "--grid eta=0.1:0.9:0: eta: the step must be above 0"},
        {maze + " --grid seed=1,2", "--grid seed=1,2: seed: the seeds are --seeds"},
        {maze + " --grid eta=0.5 --grid eta=0.7", "--grid: eta: varied twice"},
        {maze + " --seeds 1..2", "--grid: give one to three --grid KEY=..."},
        {maze + " --grid eta=0.5 --seeds 5..1", "--seeds: 5..1 is empty"},
        {maze + " --grid eta=0.5 --seeds many", "--seeds: expected A..B with whole numbers"},
        {maze + " --grid eta=0.5 --shard 4/3", "--shard: expected K/N with 1 <= K <= N"},
        {maze + " --grid eta=0.5 --shard 0/3", "--shard: expected K/N with 1 <= K <= N"},
        {maze + " --grid eta=0.5 --shard half", "--shard: expected K/N with 1 <= K <= N"},
        {maze + " --grid eta=0.5 --set speed=2", "--set: unknown parameter \"speed\""},
        {maze + " --grid max_steps=1:1000:1 --grid eta=0.001:1:0.001 --seeds 1..2",
         "--grid, --seeds: 1000000 cells x 2 seeds is 2000000 runs, more than 1000000; add --yes"},
        {" --grid eta=0.5", "sweep: --maze is required"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.args);
        const fs::path out = fresh("bad");
        const auto r = cli("sweep" + c.args + " --out " + quoted(out.string()));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_TRUE(startsWith(r.err, "qnav-cli: error: " + c.message)) << r.err;
        EXPECT_FALSE(fs::exists(out)) << "output made before the input was checked";
    }
}

TEST_F(SweepCliTest, ABadResumeExitsTwoAndLeavesTheFolderAsItWas) {
    const fs::path dir = fresh("resume-bad");
    fs::copy(reference(), dir);
    // Options besides --resume (the inputs are in the folder).
    const auto extra = cli("sweep --resume " + quoted(dir.string()) + " --seeds 1..5");
    EXPECT_EQ(extra.status, 2);
    EXPECT_TRUE(startsWith(extra.err, "qnav-cli: error: --resume: the sweep's inputs are in"))
        << extra.err;
    // A folder that is no sweep's.
    const fs::path empty = fresh("not-a-sweep");
    fs::create_directories(empty);
    const auto none = cli("sweep --resume " + quoted(empty.string()));
    EXPECT_EQ(none.status, 2);
    EXPECT_EQ(none.err,
              "qnav-cli: error: " + empty.string() + ": not a sweep's folder (no sweep.json)\n");
    // Another sweep into a folder that holds one.
    const auto other = cli("sweep --maze " + quoted(kSpiral) +
                           " --grid eta=0.3,0.7 --seeds 1..2 --out " + quoted(dir.string()));
    EXPECT_EQ(other.status, 2);
    EXPECT_TRUE(startsWith(other.err,
                           "qnav-cli: error: --out " + dir.string() + ": holds another sweep (id "))
        << other.err;
    // A sweep.json edited by hand.
    std::string sweepJson = readFile(dir / "sweep.json");
    sweepJson.replace(sweepJson.find("\"0.7\""), 5, "\"0.8\"");
    writeFile(dir / "sweep.json", sweepJson);
    const auto edited = cli("sweep --resume " + quoted(dir.string()));
    EXPECT_EQ(edited.status, 2);
    EXPECT_TRUE(startsWith(edited.err, "qnav-cli: error: " + (dir / "sweep.json").string() +
                                           ": /sweep_id: does not match"))
        << edited.err;
    sweepJson.replace(sweepJson.find("\"0.8\""), 5, "\"0.7\"");
    writeFile(dir / "sweep.json", sweepJson);
    expectSameOutputs(reference(), dir);
}

}  // namespace
}  // namespace qnav
