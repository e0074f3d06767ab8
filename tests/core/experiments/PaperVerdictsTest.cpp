// Every verdict of report.md can say yes and no: each claim judged both ways from findings made
// to sit on either side of its stated criterion, and the report quoting the criterion it used.
#include "core/experiments/PaperReportMarkdown.h"
#include "core/experiments/PaperVerdicts.h"

#include "tests/support/TestMazes.h"

#include <gtest/gtest.h>

namespace qnav {
namespace {

/// A run of 1000 steps that got out at step `escapeStep` (none: did not), its Q-values settled
/// after `settleStep`, with `before` / `after` backward moves around step 150 and the given
/// alternation fractions.
PaperFindings findings(std::optional<std::size_t> escapeStep, std::optional<std::size_t> settleStep,
                       int before = 10, int after = 2, double alternationBefore = 0.3,
                       double alternationAfter = 0.1) {
    PaperFindings f;
    f.steps = 1000;
    f.escape.episodes = 1;
    if (escapeStep) {
        f.escape.escapedEpisodes = 1;
        f.escape.firstEscapeEpisode = 1;
        f.escape.firstEscapeStepInEpisode = *escapeStep;
        f.escape.firstEscapeRunStep = *escapeStep;
    }
    f.qSettleStep = settleStep;
    f.backward.splitStep = 150;
    f.backward.before = before;
    f.backward.after = after;
    f.backward.stepsBefore = 150;
    f.backward.stepsAfter = 850;
    f.alternationBefore = alternationBefore;
    f.alternationAfter = alternationAfter;
    return f;
}

PaperVerdicts judge(const PaperFindings& f) {
    return judgePaperClaims(f, PaperReportOptions{});
}

TEST(PaperVerdicts, TheLearningStepsAreOfTheSameOrderOnlyWithinAFactorOfThree) {
    EXPECT_EQ(PaperClaimCriteria{}.fewestSameOrderSteps(), 100u);
    EXPECT_EQ(PaperClaimCriteria{}.mostSameOrderSteps(), 900u);
    for (std::size_t steps : {100u, 300u, 900u})
        EXPECT_EQ(judge(findings(steps, 200)).learningSteps.verdict, ClaimVerdict::Agrees) << steps;
    const JudgedClaim tooMany = judge(findings(901, 200)).learningSteps;
    EXPECT_EQ(tooMany.verdict, ClaimVerdict::Differs);
    EXPECT_EQ(tooMany.text, "differs: more, 901 steps (the same order is 100 to 900)");
    const JudgedClaim tooFew = judge(findings(99, 50)).learningSteps;
    EXPECT_EQ(tooFew.verdict, ClaimVerdict::Differs);
    EXPECT_EQ(tooFew.text, "differs: fewer, 99 steps (the same order is 100 to 900)");
    const JudgedClaim stuck = judge(findings(std::nullopt, 200)).learningSteps;
    EXPECT_EQ(stuck.verdict, ClaimVerdict::Differs);
    EXPECT_EQ(stuck.text, "differs: it did not get out in 1000 steps");
    // The criterion is the options', not a constant of the judge.
    PaperReportOptions wide;
    wide.criteria.sameOrderFactor = 4.0;
    EXPECT_EQ(judgePaperClaims(findings(1100, 200), wide).learningSteps.verdict,
              ClaimVerdict::Agrees);
}

TEST(PaperVerdicts, TheQValuesAgreeOnlyWhenTheySettleByStepNineHundred) {
    EXPECT_EQ(judge(findings(300, 900)).qSettle.verdict, ClaimVerdict::Agrees);
    EXPECT_EQ(judge(findings(300, 0)).qSettle.verdict, ClaimVerdict::Agrees);
    const JudgedClaim late = judge(findings(300, 901)).qSettle;
    EXPECT_EQ(late.verdict, ClaimVerdict::Differs);
    EXPECT_EQ(late.text, "differs: they settled only after step 901, later than step 900");
    EXPECT_EQ(judge(findings(300, std::nullopt)).qSettle.verdict, ClaimVerdict::Differs);
}

TEST(PaperVerdicts, TheEscapeBackingUpAndSmoothnessEachSayYesAndNo) {
    EXPECT_EQ(judge(findings(300, 200)).escape.verdict, ClaimVerdict::Agrees);
    EXPECT_EQ(judge(findings(std::nullopt, 200)).escape.verdict, ClaimVerdict::Differs);
    // 10 in 150 steps is 6.7 per 100; after: at most half that rate agrees.
    EXPECT_EQ(judge(findings(300, 200, 10, 28)).backward.verdict, ClaimVerdict::Agrees);
    EXPECT_EQ(judge(findings(300, 200, 10, 29)).backward.verdict, ClaimVerdict::Differs);
    EXPECT_EQ(judge(findings(300, 200, 0, 0)).backward.verdict, ClaimVerdict::CannotTell);
    EXPECT_EQ(judge(findings(300, 200, 10, 2, 0.3, 0.1)).smoother.verdict, ClaimVerdict::Agrees);
    EXPECT_EQ(judge(findings(300, 200, 10, 2, 0.3, 0.3)).smoother.verdict, ClaimVerdict::Differs);
    PaperFindings shortRun = findings(std::nullopt, std::nullopt);
    shortRun.backward.stepsAfter = 0;
    EXPECT_EQ(judge(shortRun).backward.verdict, ClaimVerdict::CannotTell);
    EXPECT_EQ(judge(shortRun).smoother.verdict, ClaimVerdict::CannotTell);
}

TEST(PaperVerdicts, TheReportStatesItsCriteriaAndTheRewardRangeOfItsTables) {
    SimulationParams params;
    params.seed = 11;
    params.maxSteps = 400;
    Simulation paperTables(testing::bundledMaze(), params);
    paperTables.runAll();
    PaperReportOptions options;
    const std::string report =
        paperReportMarkdown(paperTables, analysePaperRun(paperTables, options), options);
    EXPECT_NE(report.find("### How the verdicts are reached"), std::string::npos);
    EXPECT_NE(report.find("within a factor of 3 either way (100 to 900 steps)"), std::string::npos);
    EXPECT_NE(report.find("(Fig. 5, up to 5)"), std::string::npos) << report;
    EXPECT_NE(report.find("(Fig. 6, down to -3)"), std::string::npos);
    // Edited tables: the band the report explains is theirs.
    params.rewards.health[0][2] = 8.0;
    params.rewards.subHealth[1][0] = -6.0;
    Simulation edited(testing::bundledMaze(), params);
    edited.runAll();
    const PaperFindings found = analysePaperRun(edited, options);
    ASSERT_FALSE(found.qSettleStep.has_value());  // the explanation is written for unsettled runs
    const std::string editedReport = paperReportMarkdown(edited, found, options);
    EXPECT_NE(editedReport.find("(edited, up to 8)"), std::string::npos) << editedReport;
    EXPECT_NE(editedReport.find("(edited, down to -6)"), std::string::npos);
}

}  // namespace
}  // namespace qnav
