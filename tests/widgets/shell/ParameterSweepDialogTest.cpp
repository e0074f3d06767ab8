// Experiments > Parameter sweep: bad input is refused naming the field; a sweep runs in the
// background and fills the heat map; its export is the bytes of `qnav-cli sweep` for the same
// inputs; Cancel stops it with the finished cells kept; clicking a cell loads its parameters and
// typical seed into the window. Start after Cancel goes on from the finished runs, as
// `qnav-cli sweep --resume` does; the export proposes a folder that exists.
#include "core/maze/MazeJson.h"
#include "tests/widgets/support/SweepForm.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/figures/SweepHeatMapView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/ExperimentsMenu.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/ParameterSweepDialog.h"

#include <QFileDialog>
#include <QMenuBar>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace qnav;

class ParameterSweepDialogTest : public QObject {
    Q_OBJECT
  private slots:
    void theMenuOpensTheDialogBeforeHelp() {
        MainWindow window;
        QStringList top;
        for (QAction* action : window.menuBar()->actions())
            top << action->text();
        QVERIFY2(top.indexOf("E&xperiments") >= 0 &&
                     top.indexOf("E&xperiments") + 1 == top.indexOf("&Help"),
                 qPrintable(top.join(",")));
        auto* action = window.findChild<QAction*>("parameterSweep");
        QVERIFY(action);
        action->trigger();
        auto* dialog = window.findChild<ParameterSweepDialog*>("parameterSweepDialog");
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
    }

    void badInputIsRefusedNamingTheField() {
        MainWindow window;
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        const struct {
            QString key, values, seeds, expected;
        } cases[] = {
            {"eta", "0.9:0.1:0.2", "1..5", "Axis 1: eta: the range 0.9:0.1 is empty"},
            {"eta", "0.1,fast", "1..5", "Axis 1: eta: "},
            {"eta", "0.1:0.9:0", "1..5", "Axis 1: eta: the step must be above 0"},
            {"", "", "1..5", "Keys: give one to three"},
            {"eta", "0.5", "9..2", "Seeds: 9..2 is empty"},
            {"eta", "0.5", "some", "Seeds: expected A..B"},
        };
        for (const auto& c : cases) {
            dialog->setRow(0, c.key, c.values);
            dialog->setRow(1, "", "");
            dialog->setSeeds(c.seeds);
            QString error;
            QVERIFY(!dialog->start(&error));
            QVERIFY2(error.startsWith(c.expected), qPrintable(error));
            QVERIFY(!dialog->isRunning());
        }
    }

    void aSweepRunsFillsTheMapExportsTheCliBytesAndACellLoads() {
        MainWindow window;
        const QString spiral = QString(QNAV_MAZE_DIR) + "/spiral.json";
        const auto maze = loadMazeFile(spiral.toStdString());
        QVERIFY(maze.ok());
        window.controller()->setMaze(*maze, spiral);
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        dialog->setRow(0, "eta", "0.3,0.7");
        dialog->setRow(1, "beta", "0:0.6:0.6");
        dialog->setSeeds("1..6");
        QSignalSpy ended(dialog, &ParameterSweepDialog::sweepEnded);
        QString error;
        QVERIFY2(dialog->start(&error), qPrintable(error));
        QVERIFY(ended.wait(120000));
        QCOMPARE(ended.at(0).at(0).toBool(), true);
        QCOMPARE(dialog->finishedUnits(), std::size_t{24});
        for (std::size_t cell = 0; cell < 4; ++cell)
            QVERIFY(dialog->heatMapView()->data().cells.at(cell).has_value());

        // The export is what the CLI writes for the same maze, parameters, grid and seeds.
        QTemporaryDir dir;
        const QString exported = dir.filePath("gui");
        QVERIFY2(dialog->exportTo(exported, &error), qPrintable(error));
        QProcess cli;
        cli.setWorkingDirectory(QNAV_MAZE_DIR);
        cli.start(QNAV_CLI_PATH,
                  {"sweep", "--maze", "spiral.json", "--grid", "eta=0.3,0.7", "--grid",
                   "beta=0:0.6:0.6", "--seeds", "1..6", "--out", dir.filePath("cli")});
        QVERIFY(cli.waitForFinished(120000));
        QCOMPARE(cli.exitCode(), 0);
        for (const char* name : {"sweep.json", "sweep.csv", "cells.csv", "summary.json",
                                 "heatmap_escape_rate.svg", "heatmap_median_steps.png"})
            QVERIFY2(testing::fileBytes(exported + "/" + name) ==
                         testing::fileBytes(dir.filePath("cli") + "/" + name),
                     name);

        // Clicking the cell eta 0.7, beta 0.6 loads it with its typical seed.
        const auto summary = dialog->cellSummary(3);
        QVERIFY(summary.has_value());
        QSignalSpy chosen(dialog, &ParameterSweepDialog::cellChosen);
        dialog->heatMapView()->resize(600, 400);
        const auto centre = dialog->heatMapView()->centreOf(3);
        QVERIFY(centre.has_value());
        QTest::mouseClick(dialog->heatMapView(), Qt::LeftButton, {}, centre->toPoint());
        QCOMPARE(chosen.count(), 1);
        const SimulationParams& params = window.controller()->params();
        QCOMPARE(params.eta, 0.7);
        QCOMPARE(params.beta, 0.6);
        QCOMPARE(params.seed, summary->typicalSeed);
        QCOMPARE(window.controller()->simulation().history().size(), std::size_t{0});
    }

    void startAfterCancelGoesOnFromTheFinishedRunsAsAResumeDoes() {
        MainWindow window;
        const SimulationParams quick = testing::shortRuns(150);
        window.controller()->setParams(quick);
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        testing::fillOneAxis(*dialog, "eta", "0.3,0.7", "1..1500");
        QSignalSpy ended(dialog, &ParameterSweepDialog::sweepEnded);
        QString error;
        QVERIFY2(dialog->start(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(dialog->finishedUnits() > 0, 60000);
        dialog->cancel();
        QVERIFY(ended.wait(60000));
        const std::size_t finished = dialog->finishedUnits();
        QVERIFY2(finished < dialog->unitCount(), "the sweep ended before Cancel: make it longer");
        QVERIFY(dialog->start(&error));
        QCOMPARE(dialog->finishedUnits(), finished);  // kept, not run again
        QCOMPARE(dialog->findChild<QProgressBar*>("sweepProgress")->value(),
                 static_cast<int>(finished));
        QVERIFY(ended.wait(120000));
        QCOMPARE(ended.at(1).at(0).toBool(), true);
        QCOMPARE(dialog->finishedUnits(), dialog->unitCount());
        QTemporaryDir dir;
        QVERIFY2(dialog->exportTo(dir.filePath("resumed"), &error), qPrintable(error));

        // The same as the sweep run without a stop.
        ParameterSweepDialog straight(window.controller()->maze(), "", quick);
        testing::fillOneAxis(straight, "eta", "0.3,0.7", "1..1500");
        QVERIFY(testing::sweepToTheEnd(straight));
        QVERIFY(straight.exportTo(dir.filePath("straight"), &error));
        for (const char* name : {"journal.csv", "sweep.csv", "cells.csv"})
            QVERIFY2(testing::fileBytes(dir.filePath("resumed/") + name) ==
                         testing::fileBytes(dir.filePath("straight/") + name),
                     name);

        // Other inputs start afresh.
        dialog->setSeeds("1..3");
        QVERIFY(dialog->start(&error));
        QCOMPARE(dialog->finishedUnits(), std::size_t(0));
        QVERIFY(ended.wait(60000));
    }

    void theExportProposesAFolderThatExists() {
        MainWindow window;
        const SimulationParams quick = testing::shortRuns(50);
        window.controller()->setParams(quick);
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        testing::fillOneAxis(*dialog, "eta", "0.5", "1..2");
        QVERIFY(testing::sweepToTheEnd(*dialog));
        QString proposed;
        QTimer answer;
        QObject::connect(&answer, &QTimer::timeout, [&] {
            if (auto* files = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                answer.stop();
                proposed = files->directory().absolutePath();
                files->reject();
            }
        });
        answer.start(30);
        dialog->findChild<QPushButton*>("sweepExport")->click();
        QVERIFY(!proposed.isEmpty());
        QVERIFY2(QFileInfo(proposed).isDir(), qPrintable(proposed));
        QCOMPARE(proposed, QDir(SessionFiles::saveFolder()).absolutePath());
    }

    void cancelStopsTheRunsAndKeepsTheFinishedCells() {
        MainWindow window;
        ParameterSweepDialog* dialog = window.experimentsMenu()->openSweepDialog();
        dialog->setRow(0, "eta", "0.3,0.7");
        dialog->setRow(1, "", "");
        dialog->setSeeds("1..5000");
        QSignalSpy ended(dialog, &ParameterSweepDialog::sweepEnded);
        QString error;
        QVERIFY2(dialog->start(&error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(dialog->finishedUnits() > 0, 60000);
        QVERIFY(dialog->isRunning());
        QString busy;
        QVERIFY(!dialog->start(&busy));  // one sweep at a time
        dialog->cancel();
        QVERIFY(ended.wait(60000));
        QCOMPARE(ended.at(0).at(0).toBool(), false);
        QVERIFY(!dialog->isRunning());
        QVERIFY(dialog->finishedUnits() < dialog->unitCount());
        QTemporaryDir dir;
        QVERIFY(!dialog->exportTo(dir.filePath("x"), &error));
        QVERIFY2(error.contains("not finished"), qPrintable(error));
        // A closed dialog with runs in flight stops them and goes away.
        QVERIFY(dialog->start(&error));
        QTRY_VERIFY_WITH_TIMEOUT(dialog->finishedUnits() > 0, 60000);
        QPointer<ParameterSweepDialog> guard(dialog);
        dialog->close();
        QTRY_VERIFY_WITH_TIMEOUT(guard.isNull(), 60000);
    }
};

QTEST_MAIN(ParameterSweepDialogTest)
#include "ParameterSweepDialogTest.moc"
