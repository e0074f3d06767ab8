// qnav-cli reproduce, compare and scenarios as a user runs them: the files they write, the
// report's numbers against its own CSV files, no display needed, and exit status 2 with a
// message for bad input.
#include "tests/app/cli/CliProcess.h"
#include "tests/core/experiments/PaperReportParsing.h"

#include "core/config/Scenarios.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace qnav {
namespace {

namespace fs = std::filesystem;

constexpr char kSuiteTag[] = "classroom";

/// No display and no Qt platform set: the figure commands must manage.
class ClassroomCli : public testing::CliProcessTest<kSuiteTag> {
  protected:
    /// `args` run with no display; `locale`, assignments such as "LANG=C", goes to env.
    static testing::CliResult cli(const std::string& args, const std::string& locale = "") {
        return CliProcessTest::cli(
            args, "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + locale, 120);
    }
};

using Result = testing::CliResult;
using testing::readFile;

const std::string kSpiral = std::string(QNAV_MAZE_DIR) + "/spiral.json";

/// reproduce and compare draw with Qt: a build without the GUI has them say so instead.
#ifdef QNAV_FIGURE_COMMANDS
#define SKIP_WITHOUT_FIGURES()
#else
#define SKIP_WITHOUT_FIGURES() GTEST_SKIP() << "qnav-cli was built without Qt (QNAV_BUILD_GUI=OFF)"
#endif

// Figs. 10 and 11 follow a Q-table: a learner without one is refused up front, nothing written.
TEST_F(ClassroomCli, ReproduceRefusesALearnerWithoutATable) {
    SKIP_WITHOUT_FIGURES();
    for (const char* learner : {"linear_q", "dqn"}) {
        const fs::path dir = fresh(std::string("reproduce-") + learner);
        const Result r =
            cli("reproduce --preset table-against-network --set learner=" + std::string(learner) +
                " --context-seeds none --out '" + dir.string() + "'");
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("has none"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "fig10_q_history.csv"));
    }
}

TEST_F(ClassroomCli, ReproduceWritesTheFourFiguresAndAReportTheCsvFilesConfirm) {
    SKIP_WITHOUT_FIGURES();
    const fs::path dir = fresh("reproduce");
    // The defaults: the bundled spiral, preset paper, the median run of seeds 1..100.
    const Result r = cli("reproduce --out '" + dir.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* figure :
         {"fig8_trajectory", "fig9_actions", "fig10_q_history", "fig11_q_states"})
        for (const char* suffix : {".png", ".svg", ".csv"}) {
            const std::string bytes = readFile(dir / (std::string(figure) + suffix));
            ASSERT_GT(bytes.size(), 500u) << figure << suffix;
            if (std::string(suffix) == ".png") {
                EXPECT_EQ(bytes.substr(1, 3), "PNG");
            } else if (std::string(suffix) == ".svg") {
                EXPECT_NE(bytes.find("<svg"), std::string::npos);
            }
        }
    const std::string report = readFile(dir / "report.md");
    EXPECT_NE(
        report.find("the run of seeds 1..100 whose steps to exit are closest to their median"),
        std::string::npos);
    EXPECT_NE(report.find("## This run among seeds 1 to 100"), std::string::npos);
    EXPECT_NE(report.find("\"after 150 steps, the action of moving backward has rarely appeared\""),
              std::string::npos);

    const auto key = testing::keyNumbers(report);
    const auto csv = testing::numbersFromCsv(
        readFile(dir / "fig8_trajectory.csv"), readFile(dir / "fig9_actions.csv"),
        readFile(dir / "fig10_q_history.csv"), SettleCriterion{}, 150);
    namespace keys = report_keys;
    EXPECT_EQ(key.at(keys::kSteps), std::to_string(csv.steps));
    EXPECT_EQ(key.at(keys::kEscaped), csv.escaped ? "yes" : "no");
    EXPECT_EQ(key.at(keys::kEscapeStep), testing::orNone(csv.escapeStep));
    EXPECT_EQ(key.at(keys::kCollisions), std::to_string(csv.collisions));
    EXPECT_EQ(key.at(keys::backwardBefore(150)), std::to_string(csv.backward.before));
    EXPECT_EQ(key.at(keys::backwardAfter(150)), std::to_string(csv.backward.after));
    EXPECT_EQ(key.at(keys::kQSettle), testing::orNone(csv.qSettleStep));
    EXPECT_EQ(key.at(keys::kGreedySettle), std::to_string(csv.greedySettleStep));
    EXPECT_NE(
        r.out.find("backward moves " + std::to_string(csv.backward.before) + " in steps 1 to 150"),
        std::string::npos)
        << r.out;
}

TEST_F(ClassroomCli, ReproduceIsByteIdenticalForTheSameSeedAndTakesItsOptions) {
    SKIP_WITHOUT_FIGURES();
    const fs::path a = fresh("a"), b = fresh("b");
    const std::string args = "reproduce --maze '" + kSpiral +
                             "' --seed 4 --steps 500 --context-seeds none --settle-window 30 "
                             "--settle-threshold 1.5 --set eta=0.4 --out ";
    ASSERT_EQ(cli(args + "'" + a.string() + "'").status, 0);
    ASSERT_EQ(cli(args + "'" + b.string() + "'").status, 0);
    for (const char* file : {"report.md", "fig8_trajectory.csv", "fig9_actions.csv",
                             "fig10_q_history.csv", "fig11_q_states.csv"})
        EXPECT_EQ(readFile(a / file), readFile(b / file)) << file;
    const std::string report = readFile(a / "report.md");
    EXPECT_NE(report.find("- Seed: 4 (given with --seed)"), std::string::npos);
    EXPECT_NE(report.find("eta 0.4"), std::string::npos);
    EXPECT_NE(report.find("within the last 30 steps"), std::string::npos);
    EXPECT_EQ(report.find("## This run among seeds"), std::string::npos);
    EXPECT_NE(readFile(a / "fig10_q_history.csv").find(",largest_q_range_30\n"), std::string::npos);
}

/// The environment of a German locale that the C library really uses, whatever locales the
/// machine has generated: localedef makes de_DE.UTF-8 into `dir` from the sources of Debian's
/// `locales` package (scripts/deps.sh installs it) and LOCPATH points there. Empty when it cannot.
std::string germanLocaleEnvironment(const fs::path& dir) {
    fs::create_directories(dir);
    const std::string made = testing::shellQuoted((dir / "de_DE.UTF-8").string());
    if (std::system(("localedef -i de_DE -f UTF-8 " + made + " >/dev/null 2>&1").c_str()) != 0)
        return {};
    return "LOCPATH=" + testing::shellQuoted(dir.string()) + " LANG=de_DE.UTF-8 LC_ALL=de_DE.UTF-8";
}

// The GUI follows the user's locale ("0,5"); the CLI's files never do: a German locale gives the
// same bytes, tick labels included, as the C locale.
TEST_F(ClassroomCli, ReproduceWritesTheSameBytesInAGermanLocale) {
    SKIP_WITHOUT_FIGURES();
    const std::string germanLocale = germanLocaleEnvironment(fresh("locales"));
    ASSERT_FALSE(germanLocale.empty()) << "localedef could not make de_DE.UTF-8";
    // The locale is real: the C library writes a decimal comma in it.
    const fs::path probe = fresh("decimal-point");
    ASSERT_EQ(std::system(("env " + germanLocale + " locale -k decimal_point >" +
                           testing::shellQuoted(probe.string()) + " 2>&1")
                              .c_str()),
              0);
    ASSERT_EQ(readFile(probe), "decimal_point=\",\"\n");
    const fs::path c = fresh("c-locale"), german = fresh("german-locale");
    // 30 steps: Q-values within about 1 of 0, so the axis ticks have decimals.
    const std::string args = "reproduce --seed 4 --steps 30 --context-seeds none --out ";
    ASSERT_EQ(cli(args + "'" + c.string() + "'", "LANG=C LC_ALL=C").status, 0);
    const Result r = cli(args + "'" + german.string() + "'", germanLocale);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* file : {"report.md", "fig8_trajectory.csv", "fig9_actions.csv",
                             "fig9_actions.svg", "fig10_q_history.svg", "fig11_q_states.svg"})
        EXPECT_TRUE(readFile(c / file) == readFile(german / file)) << file << " differs";
    const std::string svg = readFile(german / "fig11_q_states.svg");
    EXPECT_NE(svg.find(">0.5<"), std::string::npos) << "a tick at 0.5, written with a point";
}

TEST_F(ClassroomCli, ReproduceTakesTheScenariosMaze) {
    SKIP_WITHOUT_FIGURES();
    const fs::path dir = fresh("cones");
    const Result r =
        cli("reproduce --preset field-test-cones --seed 3 --context-seeds none --out '" +
            dir.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(readFile(dir / "report.md").find("- Maze: `mazes/field-test.json` (Field test"),
              std::string::npos);
}

TEST_F(ClassroomCli, ReproduceRefusesBadInput) {
    SKIP_WITHOUT_FIGURES();
    const fs::path dir = fresh("bad");
    for (const std::string& args :
         {"reproduce --preset nonsense --context-seeds none --out '" + dir.string() + "'",
          "reproduce --seed -3 --context-seeds none --out '" + dir.string() + "'",
          "reproduce --maze /no/such/maze.json --out '" + dir.string() + "'",
          "reproduce --settle-window 0 --context-seeds none --out '" + dir.string() + "'",
          "reproduce --context-seeds 9..2 --out '" + dir.string() + "'"}) {
        const Result r = cli(args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_EQ(r.err.rfind("qnav-cli: error: ", 0), 0u) << args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "report.md"));
}

TEST_F(ClassroomCli, CompareWritesTableCsvFigureAndLearningCurve) {
    SKIP_WITHOUT_FIGURES();
    const fs::path dir = fresh("compare");
    const Result r = cli(
        "compare --maze '" + kSpiral +
        "' --presets default,random,wrong-habit --seeds 1..12 --episodes 2 --steps 600 --out '" +
        dir.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = readFile(dir / "comparison.csv");
    const auto rows = testing::readCsv(csv);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[1][0], "default");
    EXPECT_EQ(rows[2][0], "random");
    EXPECT_EQ(rows[3][0], "wrong-habit");  // a scenario's parameters are accepted as a set
    EXPECT_EQ(rows[2][2], "12");
    EXPECT_EQ(rows[2][3], "0");  // the random walk does not get out in 600 steps
    const std::string md = readFile(dir / "comparison.md");
    EXPECT_NE(md.find("| random | 0/12 | 0.0% (0.0% to "), std::string::npos) << md;
    EXPECT_NE(md.find("## Learning curve"), std::string::npos);
    EXPECT_EQ(testing::readCsv(readFile(dir / "learning_curve.csv")).size(),
              3u);  // header + 2 episodes
    EXPECT_EQ(readFile(dir / "comparison.png").substr(1, 3), "PNG");
    EXPECT_NE(readFile(dir / "comparison.svg").find("<svg"), std::string::npos);
    EXPECT_NE(r.out.find("3 sets x 12 seeds in "), std::string::npos) << r.out;
}

TEST_F(ClassroomCli, CompareRefusesBadInput) {
    SKIP_WITHOUT_FIGURES();
    const fs::path dir = fresh("badcompare");
    const std::string base = "compare --maze '" + kSpiral + "' --out '" + dir.string() + "' ";
    for (const std::string& args :
         {base + "--presets default,nope --seeds 1..3",
          base + "--presets default,default --seeds 1..3", base + "--presets default --seeds 3..1",
          base + "--presets default --seeds x", base + "--presets default"}) {
        const Result r = cli(args);
        EXPECT_EQ(r.status, 2) << args << ": " << r.err;
        EXPECT_EQ(r.err.rfind("qnav-cli: error: ", 0), 0u) << args << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "comparison.csv"));
}

TEST_F(ClassroomCli, ReproduceTakesConfigAndEpisodes) {
    SKIP_WITHOUT_FIGURES();
    const fs::path config = fresh("reproduce-config").replace_extension(".json");
    testing::writeFile(config, R"({"eta": 0.3, "episodes": 2})");
    const std::string args =
        "reproduce --seed 3 --steps 60 --context-seeds none --config '" + config.string() + "'";
    const fs::path configured = fresh("configured");
    const Result r = cli(args + " --out '" + configured.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string report = readFile(configured / "report.md");
    EXPECT_NE(report.find("- Parameters: eta 0.3, "), std::string::npos) << report;
    EXPECT_NE(report.find(", at most 60 steps an episode, 2 episode(s)\n"), std::string::npos)
        << report;
    // The command the report gives to make it again keeps the file.
    EXPECT_NE(report.find(" --config " + config.string()), std::string::npos) << report;

    // --episodes lies over the config's episodes; the config's eta stays.
    const fs::path episodes = fresh("episodes");
    const Result more = cli(args + " --episodes 3 --out '" + episodes.string() + "'");
    ASSERT_EQ(more.status, 0) << more.err;
    const std::string moreReport = readFile(episodes / "report.md");
    EXPECT_NE(moreReport.find("- Parameters: eta 0.3, "), std::string::npos);
    EXPECT_NE(moreReport.find(", at most 60 steps an episode, 3 episode(s)\n"), std::string::npos)
        << moreReport;
    EXPECT_NE(moreReport.find(" --episodes 3"), std::string::npos) << moreReport;
}

TEST_F(ClassroomCli, CompareTakesConfigAndEpisodesForEverySet) {
    SKIP_WITHOUT_FIGURES();
    const fs::path config = fresh("compare-config").replace_extension(".json");
    testing::writeFile(config, R"({"max_steps": 70, "episodes": 2})");
    const std::string args = "compare --maze '" + kSpiral +
                             "' --presets default,random --seeds 1..3 --config '" +
                             config.string() + "'";
    const fs::path configured = fresh("configured");
    const Result r = cli(args + " --out '" + configured.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = testing::readCsv(readFile(configured / "comparison.csv"));
    ASSERT_EQ(rows.size(), 3u);
    ASSERT_EQ(rows[0].back(), "max_steps");
    EXPECT_EQ(rows[1].back(), "70");
    EXPECT_EQ(rows[2].back(), "70");
    EXPECT_NE(readFile(configured / "comparison.md").find(", 2 episode(s) per run"),
              std::string::npos);
    EXPECT_EQ(testing::readCsv(readFile(configured / "learning_curve.csv")).size(), 3u);

    const fs::path episodes = fresh("episodes");
    const Result more = cli(args + " --episodes 3 --out '" + episodes.string() + "'");
    ASSERT_EQ(more.status, 0) << more.err;
    EXPECT_NE(readFile(episodes / "comparison.md").find(", 3 episode(s) per run"),
              std::string::npos);
    EXPECT_EQ(testing::readCsv(readFile(episodes / "learning_curve.csv")).size(), 4u);
    EXPECT_EQ(testing::readCsv(readFile(episodes / "comparison.csv"))[1].back(), "70");
}

TEST_F(ClassroomCli, ReproduceAndCompareRefuseABadConfigBeforeAnyOutput) {
    SKIP_WITHOUT_FIGURES();
    const fs::path config = fresh("bad-config").replace_extension(".json");
    testing::writeFile(config, R"({"eta": 0.3, "etta": 0.4})");
    const fs::path out = fresh("out");
    for (const std::string& args :
         {std::string("reproduce --seed 3 --steps 60 --context-seeds none"),
          "compare --maze '" + kSpiral + "' --presets default,random --seeds 1..3"}) {
        SCOPED_TRACE(args);
        const Result r =
            cli(args + " --config '" + config.string() + "' --out '" + out.string() + "'");
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(
            r.err.rfind(
                "qnav-cli: error: " + config.string() + ": /etta: unknown parameter \"etta\"", 0),
            0u)
            << r.err;
        EXPECT_FALSE(fs::exists(out));
    }
}

TEST_F(ClassroomCli, ScenariosAreListedAndAcceptedByPreset) {
    const Result list = cli("scenarios");
    ASSERT_EQ(list.status, 0);
    for (const auto& s : scenarios()) {
        EXPECT_NE(list.out.find(s.name + ": " + s.title), std::string::npos) << s.name;
        EXPECT_NE(list.out.find("maze: mazes/" + s.mazeFile), std::string::npos) << s.name;
    }
    EXPECT_NE(list.out.find("rewards: sub-health 123 F = 5"), std::string::npos);
    EXPECT_NE(list.out.find("try: qnav-cli reproduce --preset wrong-habit --out wrong-habit"),
              std::string::npos);
    const Result markdown = cli("scenarios --markdown");
    EXPECT_EQ(markdown.status, 0);
    EXPECT_NE(markdown.out.find("- **wrong-habit**: "), std::string::npos);

    const fs::path dir = fresh("run");
    const Result run = cli("run --maze '" + kSpiral + "' --preset wrong-habit --steps 50 --out '" +
                           dir.string() + "'");
    ASSERT_EQ(run.status, 0) << run.err;
    const auto summary = nlohmann::json::parse(readFile(dir / "summary.json"));
    const auto& row = summary.at("params").at("rewards").at("sub_health").at("123");
    EXPECT_EQ(row, nlohmann::json({-3.0, -1.0, 5.0}));
    const Result unknown =
        cli("run --maze '" + kSpiral + "' --preset nope --out '" + dir.string() + "'");
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("scenarios: paper-run"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace qnav
