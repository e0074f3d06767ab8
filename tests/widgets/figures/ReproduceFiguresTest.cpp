// The paper's figures as files: what writePaperFigures writes (13 files; the report's numbers
// recomputed from its CSV files; the paper's axes and codes in the pictures) and the comparison
// figure.
#include "core/config/Scenarios.h"
#include "tests/core/experiments/PaperReportParsing.h"
#include "widgets/figures/ComparisonFigure.h"
#include "widgets/figures/ReproduceFigures.h"

#include "tests/widgets/support/TestSupport.h"

#include <QImage>
#include <QTemporaryDir>
#include "tests/support/ResultChecks.h"

#include <QtTest>

using namespace qnav;

namespace {

/// Pixels (sampled every 3rd) whose hue is near `hueDegrees` and that are strongly coloured.
int colouredPixels(const QImage& image, int hueDegrees) {
    int count = 0;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3) {
            const QColor c = image.pixelColor(x, y);
            if (c.hsvSaturation() < 150 || c.value() < 120)
                continue;
            const int distance = std::abs(c.hsvHue() - hueDegrees);
            if (std::min(distance, 360 - distance) < 20)
                ++count;
        }
    return count;
}

}  // namespace

class ReproduceFiguresTest : public QObject {
    Q_OBJECT
  private slots:
    void writesFourFiguresAndAReportItsCsvFilesConfirm() {
        SimulationParams params;
        params.seed = 19;
        Simulation simulation(testing::bundledMaze(), params);
        simulation.runAll();
        QTemporaryDir dir;
        QString error;
        QStringList written;
        PaperFigureOptions options;
        options.report.mazeFile = "mazes/spiral.json";
        QVERIFY2(writePaperFigures(simulation, dir.path(), options, &error, &written),
                 qPrintable(error));
        QCOMPARE(written.size(), 13);
        for (const QString& name : written)
            QVERIFY2(QFileInfo(dir.filePath(name)).size() > 500, qPrintable(name));

        // The report's key numbers, recomputed from the CSV files it wrote.
        const std::string report = testing::readText(dir.filePath("report.md"));
        const auto key = qnav::testing::keyNumbers(report);
        const auto csv =
            qnav::testing::numbersFromCsv(testing::readText(dir.filePath("fig8_trajectory.csv")),
                                          testing::readText(dir.filePath("fig9_actions.csv")),
                                          testing::readText(dir.filePath("fig10_q_history.csv")),
                                          options.report.settle, options.report.backwardSplitStep);
        namespace keys = report_keys;
        QCOMPARE(key.at(keys::kSteps), std::to_string(csv.steps));
        QCOMPARE(key.at(keys::kEscaped), std::string(csv.escaped ? "yes" : "no"));
        QCOMPARE(key.at(keys::kEscapeStep), qnav::testing::orNone(csv.escapeStep));
        QCOMPARE(key.at(keys::kCollisions), std::to_string(csv.collisions));
        QCOMPARE(key.at(keys::backwardBefore(150)), std::to_string(csv.backward.before));
        QCOMPARE(key.at(keys::backwardAfter(150)), std::to_string(csv.backward.after));
        QCOMPARE(key.at(keys::kQSettle), qnav::testing::orNone(csv.qSettleStep));
        QCOMPARE(key.at(keys::kGreedySettle), std::to_string(csv.greedySettleStep));
        QVERIFY(csv.largestRangeColumn == csv.largestRangeRecomputed);

        // Charts at 2x their logical size; Fig. 8 too, with the trail's early blue and late red.
        for (const char* name : {"fig9_actions.png", "fig10_q_history.png", "fig11_q_states.png"})
            QCOMPARE(QImage(dir.filePath(name)).size(), options.chartSize * 2);
        const QImage trajectory(dir.filePath("fig8_trajectory.png"));
        QCOMPARE(trajectory.size(), options.trajectorySize * 2);
        QVERIFY(colouredPixels(trajectory, 235) > 100);  // blue: the first steps
        QVERIFY(colouredPixels(trajectory, 5) > 100);    // red: the last steps (and the robot)

        // The paper's axes and codes, titles and units, in the vector files' text.
        const std::string fig9 = testing::readText(dir.filePath("fig9_actions.svg"));
        for (const char* text :
             {"0 L", "1 R", "2 F", "3 Back", "step", "action", "paper Fig. 9", "step 150"})
            QVERIFY2(fig9.find(text) != std::string::npos, text);
        const std::string fig10 = testing::readText(dir.filePath("fig10_q_history.svg"));
        for (const char* text :
             {"Q value", "paper Fig. 10", "[1 2 3] L", "[3 2 1] F", "greedy policy settled"})
            QVERIFY2(fig10.find(text) != std::string::npos, text);
        const std::string fig11 = testing::readText(dir.filePath("fig11_q_states.svg"));
        QVERIFY(fig11.find("[2 3 1] and [2 1 3]") != std::string::npos);
        const std::string fig8 = testing::readText(dir.filePath("fig8_trajectory.svg"));
        for (const char* text : {"x (m)", "y (m)", "time (step)", "paper Fig. 8", "exit region"})
            QVERIFY2(fig8.find(text) != std::string::npos, text);

        // Written again: the same CSV files and report, byte for byte.
        QTemporaryDir again;
        QVERIFY(writePaperFigures(simulation, again.path(), options, &error));
        for (const char* name : {"report.md", "fig8_trajectory.csv", "fig9_actions.csv",
                                 "fig10_q_history.csv", "fig11_q_states.csv"})
            QCOMPARE(testing::readText(again.filePath(name)),
                     testing::readText(dir.filePath(name)));
    }

    void fig11FollowsTheChosenStates() {
        SimulationParams params;
        params.maxSteps = 80;
        Simulation simulation(testing::bundledMaze(), params);
        simulation.runAll();
        QTemporaryDir dir;
        PaperFigureOptions options;
        options.chosenStates = {*rankStateFromLabel("123")};
        QString error;
        QVERIFY2(writePaperFigures(simulation, dir.path(), options, &error), qPrintable(error));
        QVERIFY(testing::readText(dir.filePath("fig11_q_states.csv"))
                    .rfind("step,episode,Q_123_L,Q_123_R,Q_123_F\n", 0) == 0);
        QVERIFY(testing::readText(dir.filePath("report.md"))
                    .find("Fig. 11: the Q-values of states [1 2 3]\n") != std::string::npos);
    }

    void comparisonFigureHasEveryPanel() {
        std::vector<ComparedSet> sets;
        for (const char* name : {"default", "random"}) {
            ComparedSet set{name, name, SimulationParams{}};
            QCOMPARE(testing::apply(set.params, applyPresetOrScenario(set.params, name)),
                     std::string());
            set.params.maxSteps = 300;
            set.params.episodes = 2;
            sets.push_back(set);
        }
        const Comparison comparison =
            runComparison(testing::bundledMaze(), "spiral.json", sets, 1, 6, 2);
        QTemporaryDir dir;
        QString error;
        QVERIFY2(saveComparisonFigure(comparison, dir.filePath("c.png"), &error),
                 qPrintable(error));
        QVERIFY2(saveComparisonFigure(comparison, dir.filePath("c.svg"), &error),
                 qPrintable(error));
        QCOMPARE(QImage(dir.filePath("c.png")).size(), comparisonFigureSize(comparison) * 2);
        const std::string svg = testing::readText(dir.filePath("c.svg"));
        for (const char* text :
             {"Wilson 95% interval", "Steps to exit", "Collisions per run", "Backward",
              "Learning curve", "episode", "default", "random", "step limit"})
            QVERIFY2(svg.find(text) != std::string::npos, text);
    }
};

QTEST_MAIN(ReproduceFiguresTest)
#include "ReproduceFiguresTest.moc"
