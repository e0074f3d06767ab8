#pragma once
// The verdict column of report.md: each of the paper's claims (Section V) set beside one run by a
// criterion stated in the report, so that a verdict can say no. The criteria are the numbers of
// PaperClaimCriteria (core/experiments/PaperFindings.h), which the report quotes.

#include "core/experiments/PaperFindings.h"

#include <cstddef>
#include <string>

namespace qnav {

enum class ClaimVerdict { Agrees, Differs, CannotTell };

/// One claim's verdict and the words the report gives it ("agrees: ...", "differs: ...").
struct JudgedClaim {
    ClaimVerdict verdict = ClaimVerdict::CannotTell;
    std::string text;
};

struct PaperVerdicts {
    JudgedClaim escape;         ///< Fig. 8: the robot gets out
    JudgedClaim learningSteps;  ///< Fig. 10: steps to the first escape, over the whole run
    JudgedClaim backward;       ///< Fig. 9: backing up becomes rarer after the split
    JudgedClaim qSettle;        ///< Figs. 10 and 11: the Q-values settle
    JudgedClaim smoother;       ///< Fig. 8: less turning back and forth later
};

/// Each claim judged by options.criteria (and options.backwardSplitStep).
PaperVerdicts judgePaperClaims(const PaperFindings& findings, const PaperReportOptions& options);

/// The criteria in words, one Markdown bullet each, for the report's "How the verdicts are
/// reached".
std::string paperCriteriaMarkdown(const PaperReportOptions& options);

}  // namespace qnav
