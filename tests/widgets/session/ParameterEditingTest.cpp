// The parameter panels kept in step with the run: a panel edit reaches the controller (with the
// reset it waits for), a reward-table edit keeps the other table and shows in the parameter
// panel, and parameters from elsewhere show in both panels.
#include "widgets/panels/ParametersPanel.h"
#include "widgets/panels/RewardTablesPanel.h"
#include "widgets/session/ParameterEditing.h"
#include "widgets/session/SimulationController.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include "tests/support/TestMazes.h"

#include <QtTest>

using namespace qnav;

namespace {

struct Panels {
    SimulationController controller;
    ParametersPanel parameters;
    RewardTablesPanel rewards;
    ParameterEditing editing{&controller, &parameters, &rewards};
};

}  // namespace

class ParameterEditingTest : public QObject {
    Q_OBJECT
  private slots:
    void panelEditsReachTheRun() {
        Panels p;
        qobject_cast<QDoubleSpinBox*>(p.parameters.editorFor("eta"))->setValue(0.25);
        QCOMPARE(p.controller.params().eta, 0.25);
        // The encoding acts only after a reset: it waits, and the reset clears it.
        qobject_cast<QComboBox*>(p.parameters.editorFor("encoding"))->setCurrentText("binned");
        QCOMPARE(p.controller.params().encoding, StateEncoding::Binned);
        QVERIFY(!p.controller.pendingKeys(ParamTiming::AfterReset).empty());
        QVERIFY(p.parameters.pendingText().contains("State encoding: after Reset learning."));
        p.controller.resetLearning();
        QVERIFY(p.controller.pendingKeys(ParamTiming::AfterReset).empty());
        QVERIFY(p.parameters.pendingText().isEmpty());
        QCOMPARE(p.controller.simulation().params().encoding, StateEncoding::Binned);
    }

    void aNextEpisodeKeyWaitsForTheNextEpisode() {
        Panels p;
        p.parameters.show();
        p.controller.setMaze(testing::bundledMaze(), "spiral.json");
        p.controller.runSteps(5);
        qobject_cast<QDoubleSpinBox*>(p.parameters.editorFor("drive_speed_mm_s"))->setValue(800);
        QVERIFY2(p.parameters.pendingText().contains("Drive speed: from the next episode."),
                 qPrintable(p.parameters.pendingText()));
        p.controller.resetEpisode();
        QVERIFY(p.parameters.pendingText().isEmpty());
    }

    void aRewardEditKeepsTheOtherTableAndShowsInTheParameterPanel() {
        Panels p;
        RewardTables before = RewardTables::paper();
        before.health[0][0] = 3.0;
        SimulationParams params = p.controller.params();
        params.rewards = before;
        p.controller.setParams(params);
        RewardTableModel* sub = p.rewards.model(RewardTableModel::Kind::SubHealth);
        QVERIFY(sub->setData(sub->index(2, 0), -6.0, Qt::EditRole));
        RewardTables expected = RewardTables::paper();  // what the panel showed, edited
        expected.subHealth[2][0] = -6.0;
        QCOMPARE(p.controller.params().rewards, expected);
        QCOMPARE(p.parameters.params().rewards, expected);
        QCOMPARE(p.rewards.model(RewardTableModel::Kind::Health)->tables(), expected);
        // The paper's values again.
        RewardTables changed = RewardTables::paper();
        changed.health[4][1] = 2.0;
        params = p.controller.params();
        params.rewards = changed;
        p.controller.setParams(params);
        p.parameters.setParams(params);
        emit p.rewards.paperValuesRestored(RewardTables::paper());
        QCOMPARE(p.controller.params().rewards, RewardTables::paper());
        QCOMPARE(p.parameters.params().rewards, RewardTables::paper());  // not the old ones
    }

    void parametersFromElsewhereShowInBothPanels() {
        Panels p;
        SimulationParams params;
        params.eta = 0.4;
        params.rewards.subHealth[1][1] = 9.0;
        p.editing.showParams(params);
        QCOMPARE(p.parameters.params(), params);
        QCOMPARE(p.rewards.model(RewardTableModel::Kind::Health)->tables(), params.rewards);
        QCOMPARE(p.rewards.model(RewardTableModel::Kind::SubHealth)->tables(), params.rewards);
        QCOMPARE(p.controller.params(), SimulationParams());  // the caller sets the run's
    }
};

QTEST_MAIN(ParameterEditingTest)
#include "ParameterEditingTest.moc"
