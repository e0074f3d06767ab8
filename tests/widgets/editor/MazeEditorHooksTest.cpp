// The maze editor in a window that is not QNav's: the hooks alone tell it where its actions, tool
// bar and docks go, which docks make room in edit mode, and which session it edits. Links the
// editor's target only, not the shell.
#include "core/maze/MazeValidator.h"
#include "tests/widgets/support/TestSupport.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/editor/MazeEditor.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/MazeView.h"
#include "widgets/session/SessionFiles.h"
#include "widgets/session/SimulationController.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>
#include <QtTest>

#include <memory>

using namespace qnav;

namespace {

/// A bare main window with what the editor hooks into.
struct BareWindow {
    BareWindow() {
        controller = new SimulationController(&window);
        controller->setMaze(testing::bundledMaze(), "spiral.json");
        files = new SessionFiles(controller, &window);
        scene = new MazeScene(&window);
        scene->setMaze(controller->maze());
        view = new MazeView(scene);
        window.setCentralWidget(view);
        fileMenu = window.menuBar()->addMenu("&File");
        quit = fileMenu->addAction("&Quit");
        toolBar = window.addToolBar("Run");
        toolBar->addAction("Run");
        for (const char* name : {"openDock", "closedDock"}) {
            auto* dock = new QDockWidget(name, &window);
            dock->setObjectName(name);
            window.addDockWidget(Qt::RightDockWidgetArea, dock);
            runDocks.push_back(dock);
        }
        window.resize(1200, 800);
        window.show();
        runDocks[1]->hide();
        editor = new MazeEditor({.window = &window,
                                 .controller = controller,
                                 .files = files,
                                 .scene = scene,
                                 .view = view,
                                 .fileMenu = fileMenu,
                                 .simulationToolBar = toolBar,
                                 .runDocks = runDocks});
    }
    ~BareWindow() { editor->document()->undoStack()->setClean(); }  // no question on close

    QMainWindow window;
    SimulationController* controller;
    SessionFiles* files;
    MazeScene* scene;
    MazeView* view;
    QMenu* fileMenu;
    QAction* quit;
    QToolBar* toolBar;
    std::vector<QDockWidget*> runDocks;
    MazeEditor* editor;
};

QStringList texts(const QList<QAction*>& actions) {
    QStringList list;
    for (const QAction* action : actions)
        list << (action->isSeparator() ? QString("--") : action->text());
    return list;
}

}  // namespace

class MazeEditorHooksTest : public QObject {
    Q_OBJECT
  private slots:
    void theEditorsActionsJoinTheGivenMenuAndToolBar() {
        BareWindow w;
        QVERIFY(QTest::qWaitForWindowExposed(&w.window));
        QCOMPARE(texts(w.fileMenu->actions()),
                 (QStringList{"&New maze", "New from &template\u2026", "&Import maze\u2026", "--",
                              "Save &maze", "Save maze &as\u2026", "--", "&Quit"}));
        QCOMPARE(texts(w.toolBar->actions()), (QStringList{"Run", "--", "Edit maze"}));
        QCOMPARE(w.toolBar->actions().back(), w.editor->editAction());
        QCOMPARE(w.editor->toolBar()->parent(), &w.window);
        QVERIFY(!w.editor->toolBar()->isVisible());
    }

    void editModeMakesRoomAndHandsTheMazeToTheSession() {
        BareWindow w;
        QVERIFY(QTest::qWaitForWindowExposed(&w.window));
        std::vector<QDockWidget*> editorDocks;
        for (QDockWidget* dock : w.window.findChildren<QDockWidget*>())
            if (std::find(w.runDocks.begin(), w.runDocks.end(), dock) == w.runDocks.end())
                editorDocks.push_back(dock);
        QCOMPARE(editorDocks.size(), std::size_t(3));  // item, problems, undo history
        w.controller->run();
        w.editor->editAction()->trigger();
        QVERIFY(w.editor->isEditing());
        QVERIFY(!w.controller->isRunning());
        QVERIFY(!w.runDocks[0]->isVisible());
        QVERIFY(w.editor->toolBar()->isVisible());
        for (QDockWidget* dock : editorDocks)
            QVERIFY(dock->isVisible());
        QVERIFY(w.window.windowTitle().contains("(editing)"));
        // An edit, then back to run mode: the session runs on the edited maze.
        Maze cone;
        cone.cones.push_back({{20.0, 20.0}, 0.12});  // far from the start and the walls
        MazeDocument* document = w.editor->document();
        document->undoStack()->push(new AddItemsCommand(document, cone, "Add"));
        QVERIFY(w.window.isWindowModified());
        QVERIFY(!hasErrors(validateMaze(document->maze())));
        w.editor->setEditMode(false);
        QCOMPARE(w.controller->maze(), document->maze());
        QCOMPARE(w.controller->maze().cones.size(), testing::bundledMaze().cones.size() + 1);
        QVERIFY(w.runDocks[0]->isVisible());
        QVERIFY(!w.runDocks[1]->isVisible());  // closed before: stays closed
        for (QDockWidget* dock : editorDocks)
            QVERIFY(!dock->isVisible());
    }

    void theSessionAsksTheEditorBeforeReplacingUnsavedEdits() {
        BareWindow w;
        int asked = 0;
        w.editor->setUnsavedChangesPrompt([&asked] {
            ++asked;
            return QMessageBox::Cancel;
        });
        QVERIFY(w.files->confirmReplaceMaze());  // nothing unsaved: no question
        QCOMPARE(asked, 0);
        Maze cone;
        cone.cones.push_back({{0.0, 0.0}, 0.12});
        MazeDocument* document = w.editor->document();
        document->undoStack()->push(new AddItemsCommand(document, cone, "Add"));
        QVERIFY(!w.files->confirmReplaceMaze());
        QCOMPARE(asked, 1);
        // Closing the window asks too, and Cancel keeps it open.
        QVERIFY(!w.window.close());
        QCOMPARE(asked, 2);
    }
};

QTEST_MAIN(MazeEditorHooksTest)
#include "MazeEditorHooksTest.moc"
