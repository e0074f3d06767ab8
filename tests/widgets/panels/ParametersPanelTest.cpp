// The parameter panel: every key's editor changes that key and no other, bad text is refused,
// and the preset box names the preset in use.
#include "core/config/ParamRegistry.h"
#include "core/config/Presets.h"
#include "widgets/panels/ParametersPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include "tests/support/ResultChecks.h"

#include <QtTest>

using namespace qnav;

class ParametersPanelTest : public QObject {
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
        // Every registry key has an editor with a tooltip: the registry's own list, not a copy.
        QVERIFY(parameterSpecs().size() > 20);
        for (const ParamSpec& spec : parameterSpecs()) {
            QVERIFY2(panel.editorFor(spec.key), spec.key.c_str());
            QVERIFY2(!panel.editorFor(spec.key)->toolTip().isEmpty(), spec.key.c_str());
        }
    }

    void everyKeysEditorChangesThatKeyAndNoOther() {
        // Each registry key in turn, through its own editor, to a value other than the one shown:
        // the panel's parameters change in that key (read by the registry's getter) and no other.
        ParametersPanel panel;
        int edited = 0;
        for (const ParamSpec& spec : parameterSpecs()) {
            const SimulationParams before = panel.params();
            QWidget* editor = panel.editorFor(spec.key);
            QVERIFY2(editor, spec.key.c_str());
            if (auto* real = qobject_cast<QDoubleSpinBox*>(editor)) {
                const double step = real->singleStep();
                real->setValue(real->value() + step <= real->maximum() ? real->value() + step
                                                                       : real->value() - step);
            } else if (auto* whole = qobject_cast<QSpinBox*>(editor)) {
                whole->setValue(whole->value() < whole->maximum() ? whole->value() + 1
                                                                  : whole->value() - 1);
            } else if (auto* line = qobject_cast<QLineEdit*>(editor)) {
                line->setText(QString::number(line->text().toULongLong() + 1));
                emit line->editingFinished();
            } else if (auto* choice = qobject_cast<QComboBox*>(editor)) {
                QVERIFY2(choice->count() > 1, spec.key.c_str());
                choice->setCurrentIndex((choice->currentIndex() + 1) % choice->count());
            } else if (auto* check = qobject_cast<QCheckBox*>(editor)) {
                check->toggle();
            } else {
                QFAIL(("no known editor for " + spec.key).c_str());
            }
            const SimulationParams after = panel.params();
            QVERIFY2(spec.get(after) != spec.get(before),
                     (spec.key + " stayed " + spec.get(before)).c_str());
            for (const ParamSpec& other : parameterSpecs())
                if (other.key != spec.key)
                    QVERIFY2(other.get(after) == other.get(before),
                             (spec.key + "'s editor changed " + other.key).c_str());
            ++edited;
        }
        QCOMPARE(edited, static_cast<int>(parameterSpecs().size()));
    }

    void thePresetBoxNamesThePresetInUseOrSaysCustom() {
        ParametersPanel panel;
        auto* box = panel.findChild<QComboBox*>();  // the first combo box is the preset's
        QVERIFY(box);
        QCOMPARE(box->currentData().toString(), QString("default"));
        QCOMPARE(box->currentText(), QString("QNav defaults"));  // the title, in English here
        SimulationParams paper;
        QCOMPARE(testing::apply(paper, applyPreset(paper, "paper-literal")), std::string());
        paper.seed = 9;  // the seed is the run's own, not the preset's
        panel.setParams(paper);
        QCOMPARE(box->currentData().toString(), QString("paper-literal"));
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
        box->setCurrentIndex(box->findData("sarsa"));
        for (QPushButton* button : panel.findChildren<QPushButton*>())
            if (button->text() == "Apply")
                button->click();
        QCOMPARE(edited.count(), 1);
        QCOMPARE(panel.params().learner, LearnerKind::Sarsa);
        QCOMPARE(panel.params().seed, std::uint64_t(9));
        QCOMPARE(box->currentData().toString(), QString("sarsa"));
    }

    void eachKeyIsNamedAndMarkedByItsTiming() {
        ParametersPanel panel;
        for (const ParamSpec& spec : parameterSpecs()) {
            auto* label = panel.findChild<QLabel*>(QString::fromStdString("label_" + spec.key));
            QVERIFY2(label, spec.key.c_str());
            const QString mark = ParametersPanel::timingMark(spec.timing);
            QCOMPARE(label->text(),
                     QString::fromStdString(spec.displayName) + (mark.isEmpty() ? "" : " " + mark));
            QVERIFY(label->toolTip().contains(QString::fromStdString(spec.key)));
            QVERIFY(label->toolTip().contains(
                QString::fromStdString("Acts " + timingText(spec.timing))));
        }
        // Millimetres in whole numbers with their unit, rates with two decimals.
        auto* far = qobject_cast<QDoubleSpinBox*>(panel.editorFor("far_mm"));
        QCOMPARE(far->text(), QString("1000 mm"));
        auto* eta = qobject_cast<QDoubleSpinBox*>(panel.editorFor("eta"));
        QCOMPARE(eta->text(), QString("0.50"));
        // A value set elsewhere is shown whole, not rounded to the usual digits.
        SimulationParams p;
        p.eta = 0.125;
        panel.setParams(p);
        QCOMPARE(eta->value(), 0.125);
    }

    void theBannerNamesWhatWaits() {
        ParametersPanel panel;
        panel.show();
        QVERIFY(panel.pendingText().isEmpty());
        panel.setPendingKeys({findParameter("physics_hz")}, {findParameter("seed")});
        QVERIFY2(panel.pendingText().contains("Physics rate: from the next episode."),
                 qPrintable(panel.pendingText()));
        QVERIFY(panel.pendingText().contains("Random seed: after Reset learning."));
        panel.setPendingKeys({}, {});
        QVERIFY(panel.pendingText().isEmpty());
    }
};

QTEST_MAIN(ParametersPanelTest)
#include "ParametersPanelTest.moc"
