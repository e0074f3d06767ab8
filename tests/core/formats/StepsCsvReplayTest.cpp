// Replays a logged run by hand: every number of steps.csv must follow from the paper's rules and
// the numbers logged before it. The CSV holds shortest round-trip numbers, so where the same
// double arithmetic is repeated in the same order the comparison is exact.
#include "core/formats/QTableFiles.h"
#include "core/maze/MazeJson.h"
#include "core/runner/Simulation.h"

#include "tests/support/CsvRows.h"
#include "tests/support/RankByHand.h"
#include "tests/support/StepsCsvText.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace qnav {
namespace {

using testing::rankLabel;
using testing::Row;
using testing::splitCsvLine;

// The paper's Figs. 5 and 6, columns L R F.
const std::map<std::string, std::array<double, 3>> kHealth{{"123", {0, 1, 5}}, {"321", {5, 1, 0}},
                                                           {"132", {0, 5, 1}}, {"312", {5, 0, 1}},
                                                           {"213", {1, 0, 5}}, {"231", {1, 5, 0}}};
const std::map<std::string, std::array<double, 3>> kSubHealth{
    {"123", {-3, -1, 0}}, {"321", {0, -1, -3}}, {"132", {-3, 0, -1}},
    {"312", {0, -3, -1}}, {"213", {-1, -3, 0}}, {"231", {-1, 0, -3}}};
const char* const kStates[6] = {"123", "132", "213", "231", "312", "321"};
const char kLetters[3] = {'L', 'R', 'F'};

std::string qColumn(const std::string& state, int action) {
    return "Q_" + state + "_" + kLetters[action];
}

class ReplayTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const auto maze = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
        ASSERT_TRUE(maze.ok());
        params_ = SimulationParams{};
        params_.seed = 7;
        params_.maxSteps = 300;
        Simulation simulation(*maze.value, params_);
        simulation.runAll();
        csv_ = testing::stepsCsvOf(simulation);
        std::istringstream in(csv_);
        std::string line;
        std::getline(in, line);
        header_ = splitCsvLine(line);
        rows_.clear();
        while (std::getline(in, line))
            rows_.emplace_back(&header_, splitCsvLine(line));
    }

    static SimulationParams params_;
    static std::string csv_;
    static std::vector<std::string> header_;
    static std::vector<Row> rows_;
};

SimulationParams ReplayTest::params_;
std::string ReplayTest::csv_;
std::vector<std::string> ReplayTest::header_;
std::vector<Row> ReplayTest::rows_;

TEST_F(ReplayTest, HeaderIsTheContract) {
    std::string expected =
        "episode,step,t_episode,x_m,y_m,heading_deg,left_mm,right_mm,front_mm,state,action,"
        "collided,next_left_mm,next_right_mm,next_front_mm,next_state,sub_health,reward,tau,"
        "q_sa_before,q_sa_after,escaped";
    for (const char* state : kStates)
        for (int a = 0; a < 3; ++a)
            expected += "," + qColumn(state, a);
    EXPECT_EQ(csv_.substr(0, csv_.find('\n')), expected);
    EXPECT_EQ(header_.size(), 22u + 18u);
    // The defaults this replay assumes.
    EXPECT_EQ(params_.eta, 0.5);
    EXPECT_EQ(params_.beta, 0.2);
    EXPECT_EQ(params_.tau0, 0.9);
    EXPECT_EQ(params_.tauDecay, 0.9);
    EXPECT_EQ(params_.protectMm, 170.0);
    EXPECT_EQ(params_.subHealthMm, 300.0);
}

TEST_F(ReplayTest, EveryRowFollowsThePapersRules) {
    ASSERT_EQ(rows_.size(), 300u);  // seed 7 does not escape within 300 steps
    const double eta = params_.eta, beta = params_.beta;
    // The Q-table before the first row: zero.
    std::map<std::string, double> q;
    for (const char* state : kStates)
        for (int a = 0; a < 3; ++a)
            q[qColumn(state, a)] = 0.0;
    double tau = params_.tau0;
    bool previousWasProtection = false;
    int protections = 0, subHealthRows = 0, collisions = 0;
    double previousTime = -1.0;

    for (std::size_t i = 0; i < rows_.size(); ++i) {
        SCOPED_TRACE("row " + std::to_string(i + 1));
        const Row& row = rows_[i];
        ASSERT_EQ(row.size(), header_.size());
        EXPECT_EQ(row.integer("episode"), 1);
        EXPECT_EQ(row.integer("step"), static_cast<int>(i) + 1);
        EXPECT_GT(row.number("t_episode"), previousTime);
        previousTime = row.number("t_episode");

        const double left = row.number("left_mm"), right = row.number("right_mm"),
                     front = row.number("front_mm");
        const double nextLeft = row.number("next_left_mm"), nextRight = row.number("next_right_mm"),
                     nextFront = row.number("next_front_mm");
        const std::string state = row.text("state"), nextState = row.text("next_state");
        for (double mm : {left, right, front, nextLeft, nextRight, nextFront}) {
            EXPECT_GE(mm, 100.0);
            EXPECT_LE(mm, 4335.0);
        }
        // States are the ranks of the logged readings.
        EXPECT_EQ(state, rankLabel(left, right, front));
        EXPECT_EQ(nextState, rankLabel(nextLeft, nextRight, nextFront));
        // The observation after a step is the one the next step decides on.
        if (i + 1 < rows_.size()) {
            EXPECT_EQ(rows_[i + 1].number("left_mm"), nextLeft);
            EXPECT_EQ(rows_[i + 1].number("right_mm"), nextRight);
            EXPECT_EQ(rows_[i + 1].number("front_mm"), nextFront);
        }

        // Protection: below 170 mm, unless the previous move already was one.
        const int action = row.integer("action");
        const bool tooClose = std::min({left, right, front}) < params_.protectMm;
        const bool protection = tooClose && !previousWasProtection;
        EXPECT_EQ(action == 3, protection);
        ASSERT_GE(action, 0);
        ASSERT_LE(action, 3);

        // Sub-health from the readings after the move.
        const bool subHealth = std::min({nextLeft, nextRight, nextFront}) < params_.subHealthMm;
        EXPECT_EQ(row.integer("sub_health"), subHealth ? 1 : 0);
        subHealthRows += subHealth ? 1 : 0;
        collisions += row.integer("collided");
        EXPECT_EQ(row.integer("escaped"), 0);

        // The temperature used for this choice.
        EXPECT_EQ(row.number("tau"), tau);

        if (protection) {
            ++protections;
            EXPECT_EQ(row.number("reward"), 0.0);
            EXPECT_EQ(row.text("q_sa_before"), "");
            EXPECT_EQ(row.text("q_sa_after"), "");
            for (const auto& [column, value] : q)
                EXPECT_EQ(row.number(column), value) << column;
        } else {
            const auto& table = subHealth ? kSubHealth : kHealth;
            const double reward = table.at(state)[static_cast<std::size_t>(action)];
            EXPECT_EQ(row.number("reward"), reward);
            const std::string column = qColumn(state, action);
            const double before = q.at(column);
            EXPECT_EQ(row.number("q_sa_before"), before);
            // Q(s,a) <- (1 - eta) Q(s,a) + eta (r + beta max_a' Q(s',a')), with the table as it
            // was before this update (the previous row's Q columns).
            double maxNext = q.at(qColumn(nextState, 0));
            for (int a = 1; a < 3; ++a)
                maxNext = std::max(maxNext, q.at(qColumn(nextState, a)));
            const double target = reward + beta * maxNext;
            const double after = (1.0 - eta) * before + eta * target;
            EXPECT_EQ(row.number("q_sa_after"), after);
            // Only Q(s,a) changed.
            q[column] = after;
            for (const auto& [name, value] : q)
                EXPECT_EQ(row.number(name), value) << name;
            tau = std::max(params_.tauMin, tau * params_.tauDecay);
        }
        previousWasProtection = protection;
    }
    // The run exercised every branch of the rules.
    EXPECT_GT(protections, 0);
    EXPECT_GT(subHealthRows, 0);
    EXPECT_LT(protections, 150);
    (void)collisions;
}

TEST_F(ReplayTest, PosesAndTimesAreConsistent) {
    // A move takes 0.1 m or 15 deg at 0.5 m/s or 100 deg/s over 1/60 s sub-steps: the time
    // between decisions is a whole number of sub-steps, at most 0.2 s.
    for (std::size_t i = 1; i < rows_.size(); ++i) {
        const double dt = rows_[i].number("t_episode") - rows_[i - 1].number("t_episode");
        EXPECT_GT(dt, 0.0);
        EXPECT_LE(dt, 0.2 + 1e-5);  // t_episode is single precision
        EXPECT_NEAR(dt * 60.0, std::round(dt * 60.0), 1e-3);
        const double dx = rows_[i].number("x_m") - rows_[i - 1].number("x_m");
        const double dy = rows_[i].number("y_m") - rows_[i - 1].number("y_m");
        EXPECT_LE(std::hypot(dx, dy), 0.1 + 0.01);
        const double heading = rows_[i].number("heading_deg");
        EXPECT_GT(heading, -180.0);
        EXPECT_LE(heading, 180.0);
    }
    EXPECT_EQ(rows_[0].number("x_m"), 0.0);
    EXPECT_EQ(rows_[0].number("y_m"), 0.0);
    EXPECT_NEAR(rows_[0].number("heading_deg"), 90.0, 1e-4);
}

TEST_F(ReplayTest, TheLastRowsQTableIsQtableCsv) {
    const auto maze = loadMazeFile(std::string(QNAV_MAZE_DIR) + "/spiral.json");
    Simulation simulation(*maze.value, params_);
    simulation.runAll();
    const std::string table = qTableCsv(simulation.qTable(), simulation.encoder());
    std::istringstream in(table);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "state,L,R,F");
    int count = 0;
    while (std::getline(in, line)) {
        const auto cells = splitCsvLine(line);
        ASSERT_EQ(cells.size(), 4u);
        for (int a = 0; a < 3; ++a)
            EXPECT_EQ(cells[static_cast<std::size_t>(a) + 1],
                      rows_.back().text(qColumn(cells[0], a)));
        ++count;
    }
    EXPECT_EQ(count, 6);
}

}  // namespace
}  // namespace qnav
