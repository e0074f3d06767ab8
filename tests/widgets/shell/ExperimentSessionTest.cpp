// An experiment file restores the session as it was saved. Saved at step 500
// and opened in another window, the run shows the same history, charts, timeline, Q-table, tau
// and This step; running 500 more steps gives the same steps.csv bytes as running 1000 without
// saving; the status bar's numbers (escapes too) and the rear sonar cones are as they were. A
// file that does not open leaves the session as it was.
#include "core/robot/AmigoBot.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/charts/PlotLineLayer.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/session/RunPresenter.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"

#include <QChartView>
#include <QLabel>
#include <QSlider>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QXYSeries>
#include <QtTest>

using namespace qnav;

namespace {

SimulationParams lessonParams() {
    SimulationParams p;
    p.seed = 5;
    p.episodes = 50;
    return p;
}

void openLesson(MainWindow& window) {
    window.controller()->setParams(lessonParams());
    QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr,
                                     OnFailure::Quiet));
    window.resize(1366, 768);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
}

/// What the window shows of the run: each chart line's name, point count and last point, the
/// timeline's range and position, and This step's text.
QStringList shown(MainWindow& window) {
    window.prepareForScreenshot();  // every chart tab brought up to date, not only the visible
    QCoreApplication::processEvents();
    QStringList out;
    const auto line = [&out](const QString& name, const QList<QPointF>& points) {
        if (!points.isEmpty())
            out << QString("%1: %2 points, last (%3, %4)")
                       .arg(name)
                       .arg(points.size())
                       .arg(points.back().x())
                       .arg(points.back().y());
    };
    for (QChartView* view : window.findChildren<QChartView*>()) {
        const QString title = view->chart()->title();
        for (QAbstractSeries* series : view->chart()->series())
            if (auto* xy = qobject_cast<QXYSeries*>(series))
                line(title + " " + xy->name(), xy->points());
        // The Q-value figures draw their lines on a layer of their own.
        for (QGraphicsItem* item : view->chart()->childItems())
            if (auto* layer = dynamic_cast<PlotLineLayer*>(item))
                for (std::size_t i = 0; i < layer->lineCount(); ++i)
                    line(QString("%1 line %2").arg(title).arg(i), layer->points(i));
    }
    const auto* timeline = window.findChild<QSlider*>("timeline");
    out << QString("timeline %1..%2 at %3")
               .arg(timeline->minimum())
               .arg(timeline->maximum())
               .arg(timeline->value());
    out << window.findChild<QTextBrowser*>("decisionText")->toPlainText();
    return out;
}

}  // namespace

class ExperimentSessionTest : public QObject {
    Q_OBJECT
  private slots:
    void savedAt500AndOpenedItGoesOnAsIfNeverSaved() {
        QTemporaryDir dir;
        const QString file = dir.filePath("lesson.json");
        QString error;

        MainWindow straight;
        openLesson(straight);
        straight.controller()->runSteps(200);
        // An edit on the way: the journal keeps it, and the opened run has it at the same step.
        SimulationParams edited = lessonParams();
        edited.eta = 0.35;
        straight.controller()->setParams(edited);
        straight.controller()->runSteps(300);
        QCOMPARE(straight.controller()->simulation().history().size(), std::size_t(500));
        QVERIFY2(straight.files()->saveExperiment(file, &error, OnFailure::Quiet),
                 qPrintable(error));
        const QStringList atSave = shown(straight);
        QVERIFY(atSave.size() > 5);  // charts with lines, the timeline, This step

        MainWindow opened;
        openLesson(opened);
        opened.controller()->runSteps(37);  // a session of its own, replaced by the file
        QVERIFY2(opened.files()->openExperiment(file, &error, OnFailure::Quiet), qPrintable(error));
        const Simulation& sim = opened.controller()->simulation();
        QCOMPARE(sim.history().size(), std::size_t(500));
        QCOMPARE(sim.tau(), straight.controller()->simulation().tau());
        QCOMPARE(sim.qTable().values(), straight.controller()->simulation().qTable().values());
        QCOMPARE(opened.controller()->params().eta, 0.35);
        QVERIFY(!opened.controller()->isRunning());
        const QStringList afterOpen = shown(opened);
        QCOMPARE(afterOpen, atSave);

        straight.controller()->runSteps(500);
        opened.controller()->runSteps(500);
        QVERIFY(straight.files()->exportStepsCsv(dir.filePath("straight.csv"), &error,
                                                 OnFailure::Quiet));
        QVERIFY(
            opened.files()->exportStepsCsv(dir.filePath("opened.csv"), &error, OnFailure::Quiet));
        const QByteArray a = testing::fileBytes(dir.filePath("straight.csv"));
        QVERIFY(a.count('\n') > 1000);
        QVERIFY2(a == testing::fileBytes(dir.filePath("opened.csv")),
                 "1000 steps with a save and open at 500 differ from 1000 without");
    }

    void theStatusBarAndTheRearConesAreAsTheyWereSaved() {
        QTemporaryDir dir;
        const QString file = dir.filePath("escapes.json");
        QString error;
        MainWindow saved;
        openLesson(saved);
        saved.controller()->runSteps(3000);
        QVERIFY2(saved.controller()->escapes() > 0, "no escape in 3000 steps: pick another run");
        saved.presenter()->refreshAll();
        const QString statusAtSave = saved.findChild<QLabel*>("statusText")->text();
        QVERIFY2(statusAtSave.contains(QString("escapes %1").arg(saved.controller()->escapes())),
                 qPrintable(statusAtSave));
        QVERIFY2(saved.files()->saveExperiment(file, &error, OnFailure::Quiet), qPrintable(error));

        MainWindow opened;
        openLesson(opened);
        QVERIFY2(opened.files()->openExperiment(file, &error, OnFailure::Quiet), qPrintable(error));
        opened.presenter()->refreshAll();
        QCOMPARE(opened.controller()->escapes(), saved.controller()->escapes());
        QCOMPARE(opened.findChild<QLabel*>("statusText")->text(), statusAtSave);
        // The rear units drawn as before saving (the window scans them; the replay does not).
        const SonarScan& drawn = opened.mazeScene()->robot()->snapshot().scan;
        QVERIFY(drawn.rearScanned);
        const SonarScan& before = saved.mazeScene()->robot()->snapshot().scan;
        for (int unit = amigo::kFrontSonarCount; unit < amigo::kSonarUnitCount; ++unit) {
            const auto index = static_cast<std::size_t>(unit);
            QVERIFY(drawn.units[index].echoRangeMm > 0.0);
            QCOMPARE(drawn.units[index].echoRangeMm, before.units[index].echoRangeMm);
        }
    }

    void aFileThatDoesNotReplayLeavesTheSessionAsItWas() {
        QTemporaryDir dir;
        const QString file = dir.filePath("lesson.json");
        QString error;
        MainWindow window;
        openLesson(window);
        window.controller()->runSteps(120);
        QVERIFY(window.files()->saveExperiment(file, &error, OnFailure::Quiet));
        // A checkpoint's tau no longer matches the run (a hand edit, another QNav).
        QByteArray text = testing::fileBytes(file);
        const qsizetype at = text.indexOf("\"tau\":", text.indexOf("\"run\""));
        QVERIFY(at > 0);
        text.insert(text.indexOf(':', at) + 2, "1");
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        window.controller()->runSteps(10);
        const QStringList before = shown(window);
        QVERIFY(!window.files()->openExperiment(file, &error, OnFailure::Quiet));
        QVERIFY2(error.contains("lesson.json") && error.contains("/run") &&
                     error.contains("does not replay"),
                 qPrintable(error));
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t(130));
        QCOMPARE(shown(window), before);
    }
};

QTEST_MAIN(ExperimentSessionTest)
#include "ExperimentSessionTest.moc"
