// The window's keyboard shortcuts beyond Space, N, the arrows and G (ClassroomWindowTest), each
// pressed on the window as a user does and checked by what it did: Ctrl+R and Ctrl+Shift+R reset
// the episode and the learning, + and - step the speed, the zoom keys scale the maze view and F
// fits the maze again, F11 toggles presentation mode, F1 lists the keys, Ctrl+O, Ctrl+Shift+O,
// Ctrl+S, Ctrl+E, Ctrl+I and Ctrl+Alt+S open their file dialogs, which cancelled change nothing;
// Ctrl+Shift+E enters and leaves edit mode, Ctrl+N starts a blank maze, and the undo and redo
// keys act on the edited maze.
#include "tests/widgets/support/DialogAnswers.h"
#include "tests/widgets/support/ShownWindow.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"
#include "widgets/shell/MainWindow.h"
#include "widgets/shell/PresentationMode.h"

#include <QDir>
#include <QDockWidget>
#include <QScrollBar>
#include <QToolBar>
#include <QtTest>

#include <memory>

using namespace qnav;
using testing::DialogAnswers;

namespace {

/// How far `view` is scaled now (pixels per metre; the same on both axes).
double scaleOf(const MazeView& view) {
    return view.transform().m11();
}

/// The part of the scene `view` shows.
QRectF shownRect(const MazeView& view) {
    return view.mapToScene(view.viewport()->rect()).boundingRect();
}

}  // namespace

class ShortcutsTest : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        testing::showWindow(window_, "spiral.json");
        initialTable_ = sim().qTable();
    }

    void cleanup() { testing::letGo(window_); }

    // Ctrl+Q on every platform, the offscreen one included (QKeySequence::Quit has no key there):
    // with nothing unsaved it closes the window at once.
    void ctrlQClosesTheWindow() {
        QVERIFY(window_->isVisible());
        QTest::keyClick(window_.get(), Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY(!window_->isVisible());
    }

    void ctrlRStartsANewEpisodeAndKeepsWhatWasLearned() {
        controller()->runSteps(40);
        const std::size_t steps = sim().history().size();
        const std::size_t episodes = sim().history().episodes().size();
        const QTable learned = sim().qTable();
        QVERIFY(!(learned == initialTable_));  // something to keep
        QVERIFY(sim().stepInEpisode() > 0);
        QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);
        QCOMPARE(sim().history().size(), steps);  // the steps so far stay in the history
        QCOMPARE(sim().history().episodes().size(), episodes + 1);
        QVERIFY(sim().history().episodes()[episodes - 1].finished);
        QCOMPARE(sim().stepInEpisode(), 0);
        QVERIFY(sim().qTable() == learned);
        // The robot is back at the maze's start.
        const Pose2 pose = sim().robotPose();
        QCOMPARE(pose.positionM.x(), controller()->maze().start.positionM.x());
        QCOMPARE(pose.positionM.y(), controller()->maze().start.positionM.y());
    }

    void ctrlShiftRClearsTheQTableAndTheHistory() {
        controller()->runSteps(40);
        QVERIFY(!(sim().qTable() == initialTable_));
        QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(sim().history().size(), std::size_t(0));
        QVERIFY(sim().qTable() == initialTable_);
        QCOMPARE(sim().episodeNumber(), 1);
        QCOMPARE(sim().stepInEpisode(), 0);
    }

    void plusAndMinusStepTheSpeedByOne() {
        const int last = static_cast<int>(SimulationController::speeds().size()) - 1;
        controller()->setSpeedIndex(2);
        QTest::keyClick(window_.get(), Qt::Key_Plus);
        QCOMPARE(controller()->speedIndex(), 3);
        QTest::keyClick(window_.get(), Qt::Key_Plus);
        QCOMPARE(controller()->speedIndex(), 4);
        QTest::keyClick(window_.get(), Qt::Key_Minus);
        QCOMPARE(controller()->speedIndex(), 3);
        // The number pad's keys too.
        QTest::keyClick(window_.get(), Qt::Key_Plus, Qt::KeypadModifier);
        QCOMPARE(controller()->speedIndex(), 4);
        QTest::keyClick(window_.get(), Qt::Key_Minus, Qt::KeypadModifier);
        QCOMPARE(controller()->speedIndex(), 3);
        // Neither goes past either end of the list.
        controller()->setSpeedIndex(last);
        QTest::keyClick(window_.get(), Qt::Key_Plus);
        QCOMPARE(controller()->speedIndex(), last);
        controller()->setSpeedIndex(0);
        QTest::keyClick(window_.get(), Qt::Key_Minus);
        QCOMPARE(controller()->speedIndex(), 0);
    }

    void theZoomKeysScaleTheViewAndFFitsTheMazeAgain() {
        MazeView* view = window_->mazeView();
        const double fitted = scaleOf(*view);
        const QRectF maze = window_->mazeScene()->mazeRect();
        QVERIFY(shownRect(*view).adjusted(-1e-6, -1e-6, 1e-6, 1e-6).contains(maze));
        QTest::keySequence(window_.get(), QKeySequence::ZoomIn);
        QCOMPARE(scaleOf(*view), fitted * 1.25);
        QTest::keySequence(window_.get(), QKeySequence::ZoomIn);
        QCOMPARE(scaleOf(*view), fitted * 1.25 * 1.25);
        QTest::keySequence(window_.get(), QKeySequence::ZoomOut);
        QCOMPARE(scaleOf(*view), fitted * 1.25 * 1.25 * 0.8);
        // Zoomed in and panned off: part of the maze is out of view.
        view->horizontalScrollBar()->setValue(view->horizontalScrollBar()->maximum());
        QVERIFY(!shownRect(*view).contains(maze));
        QTest::keyClick(window_.get(), Qt::Key_F);
        QCOMPARE(scaleOf(*view), fitted);
        const QRectF shown = shownRect(*view);
        QVERIFY(shown.adjusted(-1e-6, -1e-6, 1e-6, 1e-6).contains(maze));
        QVERIFY2(QLineF(shown.center(), maze.center()).length() < 2.0 / fitted,  // 2 px
                 qPrintable(QString("shown centre %1,%2, maze centre %3,%4")
                                .arg(shown.center().x())
                                .arg(shown.center().y())
                                .arg(maze.center().x())
                                .arg(maze.center().y())));
    }

    void f11TurnsPresentationModeOnAndOff() {
        QTest::keyClick(window_.get(), Qt::Key_F11);
        QVERIFY(window_->presentationMode()->isOn());
        QVERIFY(window_->isFullScreen());
        QTest::keyClick(window_.get(), Qt::Key_F11);
        QVERIFY(!window_->presentationMode()->isOn());
        QVERIFY(!window_->isFullScreen());
    }

    void f1ListsTheKeys() {
        DialogAnswers answers{QMessageBox::Ok};
        QTest::keyClick(window_.get(), Qt::Key_F1);
        QVERIFY(answers.allAnswered());
        QCOMPARE(answers.titles, QStringList{"Keyboard shortcuts"});
        QVERIFY2(answers.questions.value(0).contains("Reset episode"),
                 qPrintable(answers.questions.value(0)));
    }

    void theFileKeysOpenTheirDialogsAndCancelChangesNothing_data() {
        QTest::addColumn<QKeySequence>("keys");
        QTest::addColumn<QString>("title");
        QTest::newRow("Ctrl+O") << QKeySequence(QKeySequence::Open) << "Open maze";
        QTest::newRow("Ctrl+Shift+O") << QKeySequence("Ctrl+Shift+O") << "Open experiment";
        QTest::newRow("Ctrl+S") << QKeySequence(QKeySequence::Save) << "Save experiment";
        QTest::newRow("Ctrl+E") << QKeySequence("Ctrl+E") << "Export steps.csv";
        QTest::newRow("Ctrl+I") << QKeySequence("Ctrl+I") << "Import maze";
        // The spiral is a bundled template: Save maze asks where.
        QTest::newRow("Ctrl+Alt+S") << QKeySequence("Ctrl+Alt+S") << "Save maze";
    }

    void theFileKeysOpenTheirDialogsAndCancelChangesNothing() {
        QFETCH(QKeySequence, keys);
        QFETCH(QString, title);
        controller()->runSteps(30);
        const QTable learned = sim().qTable();
        const QString mazePath = controller()->mazePath();
        const QStringList home = QDir::home().entryList(QDir::Files);
        DialogAnswers answers{QString()};  // cancelled
        QTest::keySequence(window_.get(), keys);
        QVERIFY(answers.allAnswered());
        QCOMPARE(answers.titles, QStringList{title});
        QCOMPARE(sim().history().size(), std::size_t(30));
        QVERIFY(sim().qTable() == learned);
        QCOMPARE(controller()->mazePath(), mazePath);
        QVERIFY(window_->files()->runUnsaved());
        QCOMPARE(QDir::home().entryList(QDir::Files), home);  // nothing written where it offers
    }

    void ctrlShiftEEntersEditModeAndLeavesIt() {
        auto* qTableDock = window_->findChild<QDockWidget*>("qTableDock");
        QVERIFY(qTableDock && qTableDock->isVisible());
        QTest::keySequence(window_.get(), QKeySequence("Ctrl+Shift+E"));
        QVERIFY(window_->mazeEditor()->isEditing());
        QVERIFY(!window_->mazeScene()->robot()->isVisible());
        QVERIFY(!qTableDock->isVisible());  // the maze gets the run's docks' room
        QVERIFY(window_->mazeEditor()->toolBar()->isVisible());
        QTest::keySequence(window_.get(), QKeySequence("Ctrl+Shift+E"));
        QVERIFY(!window_->mazeEditor()->isEditing());
        QVERIFY(window_->mazeScene()->robot()->isVisible());
        QVERIFY(qTableDock->isVisible());
    }

    void ctrlNStartsABlankMazeInEditMode() {
        QVERIFY(!window_->mazeEditor()->document()->maze().walls.empty());  // the spiral's
        QTest::keySequence(window_.get(), QKeySequence::New);
        QVERIFY(window_->mazeEditor()->isEditing());
        const Maze& edited = window_->mazeEditor()->document()->maze();
        QCOMPARE(QString::fromStdString(edited.name), QString("New maze"));
        QVERIFY(edited.walls.empty());
    }

    void theUndoAndRedoKeysActInEditMode() {
        MazeDocument* document = window_->mazeEditor()->document();
        QTest::keySequence(window_.get(), QKeySequence("Ctrl+Shift+E"));
        QVERIFY(window_->mazeEditor()->isEditing());
        const std::size_t walls = document->maze().walls.size();
        Maze wall;  // one wall drawn (the drawing itself: MazeEditorTest)
        wall.walls = {{{0.0, 0.0}, {0.5, 0.0}}};
        document->undoStack()->push(new AddItemsCommand(document, wall, "add"));
        QCOMPARE(document->maze().walls.size(), walls + 1);
        QTest::keySequence(window_.get(), QKeySequence::Undo);
        QCOMPARE(document->maze().walls.size(), walls);
        QTest::keySequence(window_.get(), QKeySequence("Ctrl+Y"));
        QCOMPARE(document->maze().walls.size(), walls + 1);
        QTest::keySequence(window_.get(), QKeySequence::Undo);
        QCOMPARE(document->maze().walls.size(), walls);
        QTest::keySequence(window_.get(), QKeySequence("Ctrl+Shift+Z"));  // Linux desktops' redo
        QCOMPARE(document->maze().walls.size(), walls + 1);
    }

  private:
    SimulationController* controller() { return window_->controller(); }
    Simulation& sim() { return window_->controller()->simulation(); }

    std::unique_ptr<MainWindow> window_;
    QTable initialTable_;
};

QTEST_MAIN(ShortcutsTest)
#include "ShortcutsTest.moc"
