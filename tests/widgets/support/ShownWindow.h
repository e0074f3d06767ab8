#pragma once
// A QNav window as a test that presses its keys and uses its menus needs it: on the screen at
// 1200 x 800 and active (shortcuts go to the active window), with a bundled maze open if asked;
// and let go without the question about its unsaved run (that question: UnsavedRunTest).
#include "widgets/session/SessionFiles.h"
#include "widgets/shell/MainWindow.h"

#include <QtTest>

#include <memory>

namespace qnav::testing {

/// Makes `window` a new window, shown and active, with the bundled maze `maze` open unless empty.
inline void showWindow(std::unique_ptr<MainWindow>& window, const QString& maze = {}) {
    window = std::make_unique<MainWindow>();
    if (!maze.isEmpty())
        QVERIFY(window->files()->openMaze(QString(QNAV_MAZE_DIR) + "/" + maze, nullptr,
                                          OnFailure::Quiet));
    window->resize(1200, 800);
    window->show();
    QVERIFY(QTest::qWaitForWindowActive(window.get()));
}

/// Closes `window` without asking about its run, and lets it go.
inline void letGo(std::unique_ptr<MainWindow>& window) {
    window->files()->setAsksBeforeDiscardingRun(false);
    window.reset();
}

}  // namespace qnav::testing
