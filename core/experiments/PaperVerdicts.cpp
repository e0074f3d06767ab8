#include "core/experiments/PaperVerdicts.h"

#include "core/common/NumberFormat.h"

#include <cmath>

namespace qnav {

std::size_t PaperClaimCriteria::fewestSameOrderSteps() const {
    return static_cast<std::size_t>(std::ceil(static_cast<double>(paperSteps) / sameOrderFactor));
}

std::size_t PaperClaimCriteria::mostSameOrderSteps() const {
    return static_cast<std::size_t>(std::floor(static_cast<double>(paperSteps) * sameOrderFactor));
}

namespace {

JudgedClaim agrees(std::string why) {
    return {ClaimVerdict::Agrees, "agrees: " + why};
}
JudgedClaim differs(std::string why) {
    return {ClaimVerdict::Differs, "differs: " + why};
}
JudgedClaim cannotTell(std::string why) {
    return {ClaimVerdict::CannotTell, "cannot tell: " + why};
}

std::string stepRange(const PaperClaimCriteria& c) {
    return std::to_string(c.fewestSameOrderSteps()) + " to " +
           std::to_string(c.mostSameOrderSteps());
}

}  // namespace

PaperVerdicts judgePaperClaims(const PaperFindings& f, const PaperReportOptions& options) {
    const PaperClaimCriteria& c = options.criteria;
    const std::string split = std::to_string(options.backwardSplitStep);
    PaperVerdicts v;

    v.escape = f.escape.firstEscapeEpisode ? agrees("it got out") : differs("it did not get out");

    if (!f.escape.firstEscapeRunStep) {
        v.learningSteps = differs("it did not get out in " + std::to_string(f.steps) + " steps");
    } else {
        const std::size_t steps = *f.escape.firstEscapeRunStep;
        const std::string count = std::to_string(steps) + " steps";
        if (steps < c.fewestSameOrderSteps())
            v.learningSteps =
                differs("fewer, " + count + " (the same order is " + stepRange(c) + ")");
        else if (steps > c.mostSameOrderSteps())
            v.learningSteps =
                differs("more, " + count + " (the same order is " + stepRange(c) + ")");
        else
            v.learningSteps = agrees("the same order, " + count + " (within " + stepRange(c) + ")");
    }

    const double rateBefore = f.backward.ratePer100Before();
    const double rateAfter = f.backward.ratePer100After();
    if (f.backward.stepsAfter == 0)
        v.backward = cannotTell("the run ended by step " + split);
    else if (f.backward.before == 0 && f.backward.after == 0)
        v.backward = cannotTell("no backward moves at all in this run");
    else if (rateAfter <= c.rarerFraction * rateBefore)
        v.backward = agrees("backing up became rarer");
    else
        v.backward = differs("backing up did not become rarer");

    const std::string latest = std::to_string(c.mostSameOrderSteps());
    if (!f.qSettleStep)
        v.qSettle = differs("the Q-values did not settle (see below)");
    else if (*f.qSettleStep > c.mostSameOrderSteps())
        v.qSettle = differs("they settled only after step " + std::to_string(*f.qSettleStep) +
                            ", later than step " + latest);
    else
        v.qSettle = agrees("they settled by step " + latest);

    if (f.backward.stepsAfter < 2)
        v.smoother = cannotTell("the run ended by step " + split);
    else if (f.alternationAfter < f.alternationBefore)
        v.smoother = agrees("less back and forth later");
    else
        v.smoother = differs("no less back and forth later");
    return v;
}

std::string paperCriteriaMarkdown(const PaperReportOptions& options) {
    const PaperClaimCriteria& c = options.criteria;
    const std::string split = std::to_string(options.backwardSplitStep);
    return "- **Out of the maze** agrees when the robot's centre reached the exit in any episode.\n"
           "- **" +
           std::to_string(c.paperSteps) +
           " learning steps** agrees when the steps to the first escape, counted over the whole "
           "run, are of the same order as the paper's " +
           std::to_string(c.paperSteps) + ": within a factor of " +
           formatNumber(c.sameOrderFactor) + " either way (" + stepRange(c) + " steps).\n" +
           "- **Backward moves rarely appear** agrees when the backward moves per 100 steps after "
           "step " +
           split + " are at most " + formatNumber(100.0 * c.rarerFraction) +
           "% of the rate in steps 1 to " + split + ".\n" +
           "- **The Q-values converge** agrees when they settle (as measured above) by step " +
           std::to_string(c.mostSameOrderSteps()) + ", the same order as the paper's " +
           std::to_string(c.paperSteps) + ".\n" +
           "- **A smoother trajectory** agrees when the fraction of L-R alternations after step " +
           split + " is below the fraction up to it.\n" +
           "- \"cannot tell\" means the run is too short, or has nothing to compare.\n";
}

}  // namespace qnav
