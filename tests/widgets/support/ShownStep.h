#pragma once
// What the window shows of a replayed step, checked against the step as a run made by hand
// recorded it: the robot's pose on the maze, the current state and the whole Q-table.
#include "core/runner/StepRecord.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/shell/MainWindow.h"

#include <QtTest>

#include <vector>

namespace qnav::testing {

/// Fails the current test (QTest::currentTestFailed()) where the window does not show
/// `recorded` with the Q-table `tableAfter`.
inline void compareShownStep(MainWindow& window, const StepRecord& recorded,
                             const QTable& tableAfter) {
    const Pose2 drawn = window.mazeScene()->robot()->snapshot().pose;
    QCOMPARE(drawn.positionM.x(), static_cast<double>(recorded.xM));
    QCOMPARE(drawn.positionM.y(), static_cast<double>(recorded.yM));
    QCOMPARE(window.actionValueModel()->snapshot().currentState, static_cast<int>(recorded.state));
    QCOMPARE(window.actionValueModel()->snapshot().q.values(), tableAfter.values());
}

}  // namespace qnav::testing
