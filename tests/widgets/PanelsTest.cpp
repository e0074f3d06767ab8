// The parameter panel, the "This step" text and the whole window.
#include "core/sim/Presets.h"
#include "widgets/DecisionText.h"
#include "widgets/HistoryCharts.h"
#include "widgets/LiveView.h"
#include "widgets/MainWindow.h"
#include "widgets/ParametersPanel.h"
#include "widgets/SessionFiles.h"
#include "widgets/SimulationController.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

using namespace qnav;

class PanelsTest : public QObject {
    Q_OBJECT
  private slots:
    void parameterEditsReachTheParams() {
        ParametersPanel panel;
        QSignalSpy edited(&panel, &ParametersPanel::paramsEdited);
        auto* eta = qobject_cast<QDoubleSpinBox*>(panel.editorFor("eta"));
        QVERIFY(eta);
        eta->setValue(0.25);
        QCOMPARE(edited.count(), 1);
        QCOMPARE(panel.params().eta, 0.25);
        auto* learner = qobject_cast<QComboBox*>(panel.editorFor("learner"));
        learner->setCurrentText("sarsa");
        QCOMPARE(panel.params().learner, LearnerKind::Sarsa);
        // A bad seed is refused: no signal, the value stays.
        auto* seed = qobject_cast<QLineEdit*>(panel.editorFor("seed"));
        const auto before = edited.count();
        seed->setText("-4");
        emit seed->editingFinished();
        QCOMPARE(edited.count(), before);
        QCOMPARE(panel.params().seed, std::uint64_t(1));
        seed->setText("42");
        emit seed->editingFinished();
        QCOMPARE(panel.params().seed, std::uint64_t(42));
        // Every registry key has an editor with a tooltip.
        for (const char* key : {"tau0", "tau_min", "protect_mm", "subhealth_mm", "sonar_noise_mm",
                                "protection", "encoding"}) {
            QVERIFY2(panel.editorFor(key), key);
            QVERIFY(!panel.editorFor(key)->toolTip().isEmpty());
        }
    }

    void thePresetBoxNamesThePresetInUseOrSaysCustom() {
        ParametersPanel panel;
        auto* box = panel.findChild<QComboBox*>();  // the first combo box is the preset's
        QVERIFY(box);
        QCOMPARE(box->currentText(), QString("default"));
        SimulationParams paper;
        QVERIFY(!applyPreset(paper, "paper-literal"));
        paper.seed = 9;  // the seed is the run's own, not the preset's
        panel.setParams(paper);
        QCOMPARE(box->currentText(), QString("paper-literal"));
        // One edit away from every preset: "custom", and Apply does nothing.
        qobject_cast<QDoubleSpinBox*>(panel.editorFor("eta"))->setValue(0.3);
        QCOMPARE(box->currentIndex(), -1);
        QCOMPARE(box->placeholderText(), QString("custom"));
        QSignalSpy edited(&panel, &ParametersPanel::paramsEdited);
        for (QPushButton* button : panel.findChildren<QPushButton*>())
            if (button->text() == "Apply")
                button->click();
        QCOMPARE(edited.count(), 0);
        QCOMPARE(panel.params().eta, 0.3);
        // Choosing a preset and applying it names it again.
        box->setCurrentText("sarsa");
        for (QPushButton* button : panel.findChildren<QPushButton*>())
            if (button->text() == "Apply")
                button->click();
        QCOMPARE(edited.count(), 1);
        QCOMPARE(panel.params().learner, LearnerKind::Sarsa);
        QCOMPARE(panel.params().seed, std::uint64_t(9));
        QCOMPARE(box->currentText(), QString("sarsa"));
    }

    void updateFormulaOnTheWorkedExample() {
        DecisionDetail d;
        d.record.state = 1;  // [1 3 2]
        d.record.action = Action::Right;
        d.record.reward = 5;
        d.record.qAfter = 0.5 * 1.2 + 0.5 * (5 + 0.8 * 2.1);
        d.record.flags = StepRecord::kLearned;
        d.qBefore = 1.2;
        d.bootstrap = 2.1;
        SimulationParams p;
        p.eta = 0.5;
        p.beta = 0.8;
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        const QString text = updateFormula(d, encoder, p);
        QCOMPARE(text, QString::fromUtf8("Q([1 3 2], R) \u2190 (1 \u2212 0.5) \u00D7 1.20 + 0.5 "
                                         "\u00D7 (5.00 + 0.8 \u00D7 2.10) = 3.94"));
        d.record.action = Action::Backward;
        QVERIFY(updateFormula(d, encoder, p).contains("protection"));
    }

    void theWindowShowsEverything() {
        MainWindow window;
        window.resize(1500, 950);
        QVERIFY(window.files()->openMaze(QString(QNAV_MAZE_DIR) + "/spiral.json", nullptr, true));
        window.show();
        window.controller()->runSteps(120);
        window.prepareForScreenshot();
        QCoreApplication::processEvents();
        const QPixmap shot = window.grab();
        QCOMPARE(shot.size(), window.size());
        QVERIFY(window.findChild<QWidget*>("qTableView")->isVisible());
        QVERIFY(window.findChild<QWidget*>("chartTabs")->isVisible());
        QCOMPARE(window.liveView()->series().stepCount(), std::size_t(120));
        // Fig. 11 follows the states picked above it ([2 3 1] and [2 1 3] by default).
        const auto boxes = window.findChildren<QComboBox*>("chosenStateBox");
        QCOMPARE(boxes.size(), 2);
        QCOMPARE(boxes[0]->currentText(), QString("[2 3 1]"));
        QCOMPARE(boxes[1]->currentText(), QString("[2 1 3]"));
        boxes[1]->setCurrentIndex(0);
        QCOMPARE(window.charts()->chosenStates(), (std::vector<int>{3, 0}));
        // Scrubbing back shows an earlier step; Live returns.
        window.liveView()->showStep(10);
        QVERIFY(window.liveView()->scrubbing());
        window.liveView()->goLive();
        QVERIFY(!window.liveView()->scrubbing());
    }
};

QTEST_MAIN(PanelsTest)
#include "PanelsTest.moc"
