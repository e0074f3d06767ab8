// The "This step" text: the update written with its actual numbers.
#include "widgets/panels/DecisionText.h"

#include <QtTest>

using namespace qnav;

class DecisionTextTest : public QObject {
    Q_OBJECT
  private slots:
    void updateFormulaOnTheWorkedExample() {
        DecisionDetail d;
        d.record.state = 1;  // [1 3 2]
        d.record.action = Action::Right;
        d.record.reward = 5;
        d.qAfter = 0.5 * 1.2 + 0.5 * (5 + 0.8 * 2.1);
        d.record.flags = StepRecord::kLearned;
        d.qBefore = 1.2;
        d.bootstrap = 2.1;
        SimulationParams p;
        p.eta = 0.5;
        p.beta = 0.8;
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        const QString text = updateFormula(d, encoder, LinearFeatures{}, p);
        QCOMPARE(text, QString::fromUtf8("Q([1 3 2], R) \u2190 (1 \u2212 0.5) \u00D7 1.20 + 0.5 "
                                         "\u00D7 (5.00 + 0.8 \u00D7 2.10) = 3.94"));
        d.record.action = Action::Backward;
        d.record.flags = StepRecord::kProtection | StepRecord::kProtectionZone;
        QVERIFY(updateFormula(d, encoder, LinearFeatures{}, p).contains("protection"));
    }

    // The words follow what the step record says the agent decided, not a rule applied again
    // to the readings with the parameters of now.
    void protectionWordsFollowTheRecordedDecision() {
        const StateEncoder encoder(StateEncoding::Rank, 300, 1000);
        SimulationParams p;
        p.protectMm = 170;
        DecisionDetail d;
        d.record.readingsMm = {150, 900, 800};
        d.record.nextReadingsMm = {160, 900, 800};
        d.record.action = Action::Backward;
        d.record.flags = StepRecord::kProtection | StepRecord::kProtectionZone |
                         StepRecord::kSubHealthBefore | StepRecord::kSubHealth;
        const SonarScan scan;
        QString html = decisionHtml(d, scan, encoder, LinearFeatures{}, p, 1, 1);
        QVERIFY2(html.contains("backs up"), qPrintable(html));
        QVERIFY(!html.contains("guard"));
        QVERIFY(html.contains("<b>sub-health</b>"));

        // The same readings after a protective move: the guard let the learner choose.
        d.record.action = Action::Forward;
        d.record.flags =
            StepRecord::kProtectionZone | StepRecord::kSubHealth | StepRecord::kLearned;
        html = decisionHtml(d, scan, encoder, LinearFeatures{}, p, 1, 2);
        QVERIFY2(html.contains("(guard)"), qPrintable(html));
        QVERIFY(!html.contains("backs up"));

        // Recorded out of the zone (protection was off then): the learner chose, whatever the
        // readings and today's distance say.
        d.record.flags = StepRecord::kLearned;
        html = decisionHtml(d, scan, encoder, LinearFeatures{}, p, 1, 3);
        QVERIFY(!html.contains("(guard)"));
        QVERIFY(!html.contains("backs up"));
        QVERIFY(html.contains("<b>health</b>"));
    }
};

QTEST_MAIN(DecisionTextTest)
#include "DecisionTextTest.moc"
