// Parameter sweeps in the core: the grid read from its text, cells numbered first key slowest,
// balanced shards that cover every unit once, the journal's lines and its damaged ones, sweep.json
// read back, and results that do not depend on the thread count.
#include "core/experiments/Sweep.h"
#include "core/experiments/SweepJournal.h"
#include "core/experiments/SweepResults.h"
#include "core/runner/Simulation.h"

#include "tests/support/Files.h"
#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

namespace qnav {
namespace {

namespace fs = std::filesystem;
using Values = std::vector<std::string>;

SweepAxis axisOf(const std::string& text) {
    auto axis = parseSweepAxis(text);
    if (!axis.ok())
        ADD_FAILURE() << text << ": " << axis.errorText();
    return axis.ok() ? *axis : SweepAxis{};
}

TEST(SweepGrid, RangesListTheValuesWithTheDecimalsWritten) {
    EXPECT_EQ(axisOf("eta=0.1:0.9:0.2").values, (Values{"0.1", "0.3", "0.5", "0.7", "0.9"}));
    EXPECT_EQ(axisOf("beta=0:0.8:0.2").values, (Values{"0", "0.2", "0.4", "0.6", "0.8"}));
    // B not on the grid of steps: the last value is the last one not above B.
    EXPECT_EQ(axisOf("max_steps=100:350:100").values, (Values{"100", "200", "300"}));
    EXPECT_EQ(axisOf("tau0=5:5:1").values, (Values{"5"}));
    EXPECT_EQ(axisOf("eta=1e-1:3e-1:1e-1").values, (Values{"0.1", "0.2", "0.3"}));
}

TEST(SweepGrid, ListsTakeNumbersAndChoices) {
    const SweepAxis learner = axisOf("learner=q_learning,sarsa");
    EXPECT_EQ(learner.key, "learner");
    EXPECT_EQ(learner.values, (Values{"q_learning", "sarsa"}));
    EXPECT_EQ(axisOf("beta=0.5").values, (Values{"0.5"}));
    EXPECT_EQ(axisOf("protection=0,1").values, (Values{"0", "1"}));
}

TEST(SweepGrid, BadSpecsSayWhatIsWrong) {
    struct Case {
        std::string text;
        std::string expected;  ///< in the error text
    };
    const std::vector<Case> cases = {
        {"eta", "expected KEY=A:B:STEP"},
        {"=0.5", "expected KEY=A:B:STEP"},
        {"eta=", "expected KEY=A:B:STEP"},
        {"speed=1,2", "unknown parameter \"speed\""},
        {"eta=0.1:0.5", "eta: expected A:B:STEP or v1,v2,..."},
        {"eta=0.1:0.5:0.1:2", "eta: expected A:B:STEP or v1,v2,..."},
        {"eta=a:0.5:0.1", "eta: expected A:B:STEP with numbers"},
        {"eta=0.1:0.5:0", "eta: the step must be above 0"},
        {"eta=0.1:0.5:-0.1", "eta: the step must be above 0"},
        {"eta=0.5:0.1:0.1", "is empty (B is below A)"},
        {"max_steps=1:100000:1", "more than 1000 values"},
        {"eta=0.1,fast", "eta"},
        {"eta=0:0.5:0.25", "eta"},  // 0 is outside (0, 1]
        {"beta=0.2,0.2", "the value 0.2 is given twice"},
        {"learner=q_learning,greedy", "\"greedy\" is not one of"},
        {"learner=1:3:1", "learner"},
        {"seed=1,2", "seed: the seeds are --seeds"},
    };
    for (const auto& c : cases) {
        const auto axis = parseSweepAxis(c.text);
        ASSERT_FALSE(axis.ok()) << c.text;
        EXPECT_NE(axis.errorText().find(c.expected), std::string::npos)
            << c.text << " -> " << axis.errorText();
    }
}

TEST(SweepGrid, CellsNumberTheFirstKeySlowest) {
    const auto grid =
        SweepGrid::make({axisOf("eta=0.1:0.5:0.2"), axisOf("beta=0,0.5"), axisOf("tau0=1,2")});
    ASSERT_TRUE(grid.ok()) << grid.errorText();
    EXPECT_EQ(grid->cellCount(), 12u);
    EXPECT_EQ(grid->cellValues(0), (Values{"0.1", "0", "1"}));
    EXPECT_EQ(grid->cellValues(1), (Values{"0.1", "0", "2"}));
    EXPECT_EQ(grid->cellValues(2), (Values{"0.1", "0.5", "1"}));
    EXPECT_EQ(grid->cellValues(4), (Values{"0.3", "0", "1"}));
    EXPECT_EQ(grid->cellValues(11), (Values{"0.5", "0.5", "2"}));
    const SimulationParams params = grid->cellParams(SimulationParams{}, 7);
    EXPECT_DOUBLE_EQ(params.eta, 0.3);
    EXPECT_DOUBLE_EQ(params.beta, 0.5);
    EXPECT_DOUBLE_EQ(params.tau0, 2.0);
}

TEST(SweepGrid, RefusesNoKeysTooManyKeysAndAKeyTwice) {
    EXPECT_FALSE(SweepGrid::make({}).ok());
    EXPECT_FALSE(SweepGrid::make({axisOf("eta=0.5"), axisOf("beta=0.5"), axisOf("tau0=1"),
                                  axisOf("tau_min=0.5")})
                     .ok());
    const auto twice = SweepGrid::make({axisOf("eta=0.5"), axisOf("eta=0.7")});
    ASSERT_FALSE(twice.ok());
    EXPECT_EQ(twice.errorText(), "eta: varied twice");
}

TEST(SweepShards, ReadKOverN) {
    const auto shard = parseSweepShard("2/3");
    ASSERT_TRUE(shard.ok());
    EXPECT_EQ(*shard, (SweepShard{2, 3}));
    for (const char* bad : {"", "2", "0/3", "4/3", "a/3", "2/", "/3", "2/3/4", "-1/3", "1.5/3"})
        EXPECT_FALSE(parseSweepShard(bad).ok()) << bad;
}

TEST(SweepShards, CoverEveryUnitOnceInBalancedSlices) {
    for (std::size_t units : {1u, 2u, 7u, 100u, 1001u})
        for (std::size_t count : {1u, 2u, 3u, 8u}) {
            std::size_t next = 0, smallest = units, largest = 0;
            for (std::size_t k = 1; k <= count; ++k) {
                const UnitRange range = shardUnits(units, {k, count});
                EXPECT_EQ(range.first, next) << units << " units, shard " << k << "/" << count;
                next = range.last;
                smallest = std::min(smallest, range.size());
                largest = std::max(largest, range.size());
            }
            EXPECT_EQ(next, units);
            EXPECT_LE(largest - smallest, 1u) << units << " units in " << count;
        }
}

SweepUnitResult sampleResult() {
    return {17, 3, {{true, 242, 3, 13}, {false, 1000, 0, 2}}};
}

TEST(SweepJournal, ALineReadsBackAsItsResult) {
    const std::string line = sweepJournalLine(sampleResult());
    ASSERT_EQ(line.back(), '\n');
    EXPECT_EQ(line.substr(0, line.rfind(',')), "17,3,1:242:3:13;0:1000:0:2");
    const auto parsed = parseSweepJournalLine(line.substr(0, line.size() - 1));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, sampleResult());
}

TEST(SweepJournal, ADamagedOrCutLineIsNotTrusted) {
    const std::string line = sweepJournalLine(sampleResult());
    const std::string body = line.substr(0, line.size() - 1);
    for (std::size_t length = 0; length < body.size(); ++length)
        EXPECT_FALSE(parseSweepJournalLine(body.substr(0, length)).has_value()) << length;
    std::string changed = body;
    changed[8] = changed[8] == '4' ? '5' : '4';  // a digit of the steps
    EXPECT_FALSE(parseSweepJournalLine(changed).has_value());
}

class SweepJournalFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("qnav-sweep-journal-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(SweepJournalFile, ATruncatedLastLineIsDroppedAndTheNextLineStaysWhole) {
    const fs::path path = dir_ / "journal.csv";
    const SweepUnitResult a{0, 1, {{true, 100, 1, 2}}};
    const SweepUnitResult b{1, 2, {{false, 1000, 4, 5}}};
    {
        SweepJournalWriter writer(path);
        writer.append(a);
        writer.append(b);
    }
    // The process died while writing b's line: half of it is on the disk.
    const std::string whole = testing::readFile(path);
    const std::string lineB = sweepJournalLine(b);
    testing::writeFile(path, whole.substr(0, whole.size() - lineB.size() / 2));
    auto read = readSweepJournal(path, 10);
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read.at(0), a);
    // The resumed writer ends the cut line, so b's new line is whole and found.
    {
        SweepJournalWriter writer(path);
        writer.append(b);
    }
    read = readSweepJournal(path, 10);
    ASSERT_EQ(read.size(), 2u);
    EXPECT_EQ(read.at(1), b);
}

TEST_F(SweepJournalFile, UnitsOutsideTheSweepAndRepeatsAreIgnored) {
    const fs::path path = dir_ / "journal.csv";
    const SweepUnitResult first{2, 3, {{true, 50, 0, 0}}};
    {
        SweepJournalWriter writer(path);
        writer.append(first);
        writer.append({2, 3, {{true, 51, 0, 0}}});
        writer.append({9, 1, {{true, 50, 0, 0}}});
    }
    const auto read = readSweepJournal(path, 5);
    ASSERT_EQ(read.size(), 1u);
    EXPECT_EQ(read.at(2), first);
    EXPECT_TRUE(readSweepJournal(dir_ / "none.csv", 5).empty());
}

SweepSpec smallSpec() {
    SweepSpec spec;
    spec.mazeFile = "spiral.json";
    spec.maze = testing::bundledMaze();
    spec.params.maxSteps = 400;
    spec.grid = *SweepGrid::make({axisOf("eta=0.2,0.8"), axisOf("beta=0,0.6")});
    spec.firstSeed = 4;
    spec.lastSeed = 6;
    return spec;
}

std::vector<SweepUnitResult> runAll(const SweepSpec& spec, unsigned threads) {
    std::vector<std::size_t> units(spec.unitCount());
    for (std::size_t u = 0; u < units.size(); ++u)
        units[u] = u;
    std::map<std::size_t, SweepUnitResult> byUnit;
    runSweepUnits(spec, units, threads,
                  [&](const SweepUnitResult& r) { byUnit.emplace(r.unit, r); });
    std::vector<SweepUnitResult> ordered;
    for (const auto& [unit, result] : byUnit)
        ordered.push_back(result);
    return ordered;
}

TEST(Sweep, UnitsAreTheirCellsParametersAndSeeds) {
    const SweepSpec spec = smallSpec();
    EXPECT_EQ(spec.unitCount(), 12u);
    EXPECT_EQ(spec.cellOfUnit(7), 2u);
    EXPECT_EQ(spec.seedOfUnit(7), 5u);
    // Unit 7 is cell 2 (eta 0.8, beta 0) with seed 5: the same run as made by hand.
    SimulationParams params = spec.params;
    params.eta = 0.8;
    params.beta = 0.0;
    params.seed = 5;
    Simulation simulation(spec.maze, params);
    simulation.runAll();
    const SweepUnitResult unit = runSweepUnit(spec, 7);
    EXPECT_EQ(unit.seed, 5u);
    EXPECT_EQ(unit.episodes, episodeOutcomes(simulation.history()));
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCount) {
    const SweepSpec spec = smallSpec();
    const auto one = runAll(spec, 1);
    const auto three = runAll(spec, 3);
    ASSERT_EQ(one.size(), spec.unitCount());
    EXPECT_EQ(one, three);
    EXPECT_EQ(sweepRowsCsv(spec, one), sweepRowsCsv(spec, three));
    // The cells differ (the sweep measures something).
    const auto cells = summariseSweep(spec, one);
    ASSERT_EQ(cells.size(), 4u);
    std::set<double> medians;
    for (const auto& c : cells)
        medians.insert(c.steps.median);
    EXPECT_GT(medians.size(), 1u);
}

TEST(Sweep, CancelStopsStartingUnits) {
    const SweepSpec spec = smallSpec();
    std::vector<std::size_t> units(spec.unitCount());
    for (std::size_t u = 0; u < units.size(); ++u)
        units[u] = u;
    std::atomic<bool> cancel{false};
    std::size_t finished = 0;
    runSweepUnits(
        spec, units, 1,
        [&](const SweepUnitResult&) {
            if (++finished == 3)
                cancel = true;
        },
        &cancel);
    EXPECT_EQ(finished, 3u);
}

TEST(Sweep, CellsSummariseTheirSeeds) {
    SweepSpec spec = smallSpec();
    std::vector<SweepUnitResult> results;
    // Cell 0: seeds 4, 5, 6 escape in 300, 100, 200 steps; the other cells never escape.
    const int steps[3] = {300, 100, 200};
    for (std::size_t u = 0; u < spec.unitCount(); ++u) {
        const bool cellZero = spec.cellOfUnit(u) == 0;
        const int s = cellZero ? steps[u % 3] : 150;
        results.push_back({u, spec.seedOfUnit(u), {{cellZero, s, 1, 2}}});
    }
    const auto cells = summariseSweep(spec, results);
    EXPECT_EQ(cells[0].escape.successes, 3u);
    EXPECT_DOUBLE_EQ(cells[0].steps.median, 200.0);
    EXPECT_EQ(cells[0].typicalSeed, 6u);
    EXPECT_EQ(cells[1].escape.successes, 0u);
    EXPECT_EQ(cells[1].typicalSeed, 4u);  // all tie: the smallest seed
    const std::string csv = sweepCellsCsv(spec, cells);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "eta,beta,runs,escaped,escape_rate,escape_ci95_low,escape_ci95_high,steps_min,"
              "steps_q1,steps_median,steps_q3,steps_max,mean_collisions,mean_backward_moves,"
              "typical_seed");
    const std::string rows = sweepRowsCsv(spec, results);
    EXPECT_EQ(rows.substr(0, rows.find('\n')).substr(0, 20), "eta,beta,seed,escape");
}

TEST(SweepFileJson, ReadsBackTheSameSweepAndRefusesAChangedOne) {
    const SweepSpec spec = smallSpec();
    const std::string text = sweepFileJson(spec, {2, 3}).dump(2);
    const auto file = sweepFileFromJson(text);
    ASSERT_TRUE(file.ok()) << file.errorText();
    EXPECT_EQ(file->id, sweepId(spec));
    EXPECT_EQ(file->shard, (SweepShard{2, 3}));
    EXPECT_EQ(file->spec.grid.axes(), spec.grid.axes());
    EXPECT_EQ(sweepFileJson(file->spec, file->shard).dump(2), text);
    // The id names the inputs: another seed range is another sweep.
    SweepSpec other = spec;
    other.lastSeed = 7;
    EXPECT_NE(sweepId(other), sweepId(spec));
    // A hand-edited input no longer matches its id.
    std::string edited = text;
    edited.replace(edited.find("\"0.8\""), 5, "\"0.9\"");
    const auto refused = sweepFileFromJson(edited);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.errorText().substr(0, 10), "/sweep_id:");
}

}  // namespace
}  // namespace qnav
