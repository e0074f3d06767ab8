#include "widgets/panels/DecisionText.h"

#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/StateLegend.h"
#include "widgets/text/ValueRowText.h"
#include "widgets/text/ValueText.h"

#include <QLocale>

#include <algorithm>
#include <cmath>
#include <functional>

namespace qnav {

namespace {
/// A parameter or a reward as it was set ("0.2", "5"), in the user's format.
QString setting(double v) {
    return QLocale().toString(v, 'g', 6);
}
/// A policy that does not learn, named for the reader.
QString policyText(PolicyKind policy) {
    switch (policy) {
        case PolicyKind::Learned:
            return QObject::tr("learned");
        case PolicyKind::Random:
            return QObject::tr("random");
        case PolicyKind::LargestDistance:
            return QObject::tr("largest-distance");
    }
    return {};
}
QString actionName(Action a, const SimulationParams& p) {
    switch (a) {
        case Action::Left:
            return QObject::tr("L (turn left %L1\u00B0)").arg(p.turnDeg);
        case Action::Right:
            return QObject::tr("R (turn right %L1\u00B0)").arg(p.turnDeg);
        case Action::Forward:
            return QObject::tr("F (forward %L1 mm)").arg(p.forwardMm);
        case Action::Backward:
            return QObject::tr("Back (protective, %L1 mm)").arg(p.backwardMm);
    }
    return {};
}
QString label(const StateEncoder& encoder, int state) {
    return QString::fromStdString(stateVectorText(encoder.label(state)));
}
}  // namespace

namespace {
/// How many changed values "This step" lists before it says how many more there are.
constexpr std::size_t kChangesListed = 6;

QString letter(Action a) {
    return QString::fromUtf8(actionLetter(a).data());
}

/// The TD error line of the many-value learners: delta = target - Q(s, a) with its numbers.
QString tdErrorText(const DecisionDetail& d, const SimulationParams& p, const QString& value) {
    const double delta = d.target - d.qBefore;
    const QString bootstrap =
        d.terminated
            ? QString()
            : QStringLiteral(" + %1 \u00D7 %2").arg(setting(p.beta), valueText(d.bootstrap));
    return QObject::tr("\u03B4 = r%1 \u2212 %2 = %3%4 \u2212 %5 = %6")
        .arg(d.terminated ? QString() : QObject::tr(" + \u03B2 \u00D7 next value"), value,
             valueText(d.record.reward, 2), bootstrap, valueText(d.qBefore), valueText(delta));
}

/// The values a step moved, the largest trace or feature first (for the traces: this step's own
/// value, then the steps just before it), kChangesListed of them and how many more, each written
/// by `line`.
QString movedValuesText(std::vector<ValueChange> changes,
                        const std::function<QString(const ValueChange&)>& line) {
    std::stable_sort(changes.begin(), changes.end(),
                     [](const ValueChange& a, const ValueChange& b) {
                         return std::abs(a.weight) > std::abs(b.weight);
                     });
    QString text;
    for (std::size_t i = 0; i < changes.size() && i < kChangesListed; ++i)
        text += "\n  " + line(changes[i]);
    if (changes.size() > kChangesListed)
        text += "\n  " + QObject::tr("and %n more", nullptr,
                                     static_cast<int>(changes.size() - kChangesListed));
    return text;
}

/// Q(lambda) and SARSA(lambda): the TD error, what the traces did, and every value they moved.
QString traceUpdateText(const DecisionDetail& d, const StateEncoder& encoder,
                        const SimulationParams& p) {
    const auto& r = d.record;
    const QString value =
        QStringLiteral("Q(%1, %2)").arg(label(encoder, r.state), letter(r.action));
    QString text = tdErrorText(d, p, value) + "\n";
    text += d.traceDecay == 0.0 && d.learner == LearnerKind::QLambda
                ? QObject::tr("Traces cut (Watkins): the action was not the greedy one; ")
                : QObject::tr("Traces decayed by \u03B2 \u00D7 \u03BB = %1; ")
                      .arg(setting(d.traceDecay));
    text += QObject::tr("every traced value moves by \u03B7 \u00D7 \u03B4 \u00D7 e = %1 \u00D7 e:")
                .arg(valueText(d.valueStep));
    return text + movedValuesText(d.changes, [&](const ValueChange& c) {
               return QObject::tr("Q(%1, %2): %3 \u2192 %4 (e = %5)")
                   .arg(label(encoder, c.row), letter(c.action), valueText(c.before),
                        valueText(c.after), valueText(c.weight, 3));
           });
}

/// Linear Q: the TD error, the normalised step, and the features that moved most.
QString linearUpdateText(const DecisionDetail& d, const LinearFeatures& features,
                         const SimulationParams& p) {
    const auto& r = d.record;
    QString text = tdErrorText(d, p, QStringLiteral("Q(o, %1)").arg(letter(r.action))) + "\n";
    double squaredNorm = 0.0;
    for (const ValueChange& c : d.changes)
        squaredNorm += c.weight * c.weight;
    text +=
        QObject::tr(
            "Step \u03B7 / |\u03C6|\u00B2 \u00D7 \u03B4 = %1 / %2 \u00D7 \u03B4 = %3; each "
            "w(f, %4) moves by it times \u03C6(f), the most active:")
            .arg(setting(p.eta), valueText(squaredNorm), valueText(d.valueStep), letter(r.action));
    text += movedValuesText(d.changes, [&](const ValueChange& c) {
        return QObject::tr("w(%1, %2): %3 \u2192 %4 (\u03C6 = %5)")
            .arg(featureLabel(features, c.row), letter(c.action), valueText(c.before),
                 valueText(c.after), valueText(c.weight, 3));
    });
    text += "\n" + QObject::tr("Q(o, %1): %2 \u2192 %3")
                       .arg(letter(r.action), valueText(d.qBefore), valueText(d.qAfter));
    return text;
}
/// DQN: the new transition's TD target, and the minibatch step on the network.
QString networkUpdateText(const DecisionDetail& d, const SimulationParams& p) {
    const auto& r = d.record;
    QString text = QObject::tr("Target r%1 = %2 (the target network's best next value)")
                       .arg(d.terminated ? QString()
                                         : QStringLiteral(" + %1 \u00D7 %2")
                                               .arg(setting(p.beta), valueText(d.bootstrap)),
                            valueText(d.target)) +
                   "\n";
    if (d.trainedBatch)
        text += QObject::tr(
                    "Adam step (rate %1) on a minibatch of %2 transitions drawn from the replay "
                    "ring: mean Huber loss %3")
                    .arg(setting(p.dqnLearningRate))
                    .arg(p.dqnBatch)
                    .arg(valueText(d.batchLoss, 4));
    else
        text += QObject::tr("Stored for replay; training begins when the ring holds %1 transitions")
                    .arg(p.dqnBatch);
    text += "\n" + QObject::tr("Q(o, %1): %2 \u2192 %3")
                       .arg(letter(r.action), valueText(d.qBefore), valueText(d.qAfter));
    return text;
}
}  // namespace

QString updateFormula(const DecisionDetail& d, const StateEncoder& encoder,
                      const LinearFeatures& features, const SimulationParams& p) {
    const auto& r = d.record;
    if (r.has(StepRecord::kProtection))
        return QObject::tr("No update on a protection move.");
    if (!r.has(StepRecord::kLearned))
        return QObject::tr("No update: the %1 policy does not learn.").arg(policyText(p.policy));
    if (usesTraces(d.learner))
        return traceUpdateText(d, encoder, p);
    if (learnsLinearWeights(d.learner))
        return linearUpdateText(d, features, p);
    if (learnsNetwork(d.learner))
        return networkUpdateText(d, p);
    const QString target =
        d.terminated ? valueText(r.reward, 2)
                     : QStringLiteral("%1 + %2 \u00D7 %3")
                           .arg(valueText(r.reward, 2), setting(p.beta), valueText(d.bootstrap));
    return QStringLiteral("Q(%1, %2) \u2190 (1 \u2212 %3) \u00D7 %4 + %3 \u00D7 (%5) = %6")
        .arg(label(encoder, r.state), QString::fromUtf8(actionLetter(r.action).data()),
             setting(p.eta), valueText(d.qBefore), target, valueText(d.qAfter));
}

QString decisionHtml(const DecisionDetail& d, const SonarScan& scan, const StateEncoder& encoder,
                     const LinearFeatures& features, const SimulationParams& p, int episode,
                     int stepInEpisode) {
    const auto& r = d.record;
    QString html;
    html += QObject::tr("<b>Step %1</b> of episode %2 &nbsp; t = %3 s<br>")
                .arg(stepInEpisode)
                .arg(episode)
                .arg(valueText(r.tEpisodeS, 1));
    html += QObject::tr("<b>Sonar</b> (mm): ");
    const char* colors[] = {"#286edc", "#286edc", "#1ea046", "#1ea046", "#e17814", "#e17814"};
    for (int i = 0; i < 6; ++i)
        html += QStringLiteral("<span style='color:%1'>s%2&nbsp;%3</span> ")
                    .arg(colors[i])
                    .arg(i)
                    .arg(scan.units[static_cast<std::size_t>(i)].rangeMm, 0, 'f', 0);
    html += "<br>";
    html += QObject::tr(
                "<b>Grouped</b>: left = min(s0, s1) = %1, right = min(s4, s5) = %2, front = "
                "min(s2, s3) = %3<br>")
                .arg(r.readingsMm[0])
                .arg(r.readingsMm[1])
                .arg(r.readingsMm[2]);
    html += QObject::tr("<b>State</b> s = %1 &nbsp;(%2)<br>")
                .arg(label(encoder, r.state), stateLegend(encoder).toHtmlEscaped());
    const int minimum = std::min({r.readingsMm[0], r.readingsMm[1], r.readingsMm[2]});
    if (r.has(StepRecord::kProtection)) {
        html += QObject::tr(
                    "<b>Protection</b>: %1 mm &lt; %2 mm, so the robot backs up %3 mm (no choice, "
                    "no update)<br>")
                    .arg(minimum)
                    .arg(p.protectMm)
                    .arg(p.backwardMm);
    } else {
        if (r.guarded())
            html += QObject::tr(
                        "<b>Protection</b>: %1 mm &lt; %2 mm, but the last move was already "
                        "protective: the learner chooses (guard)<br>")
                        .arg(minimum)
                        .arg(p.protectMm);
        else if (minimum < p.protectMm)  // out of the zone though this close: protection was off
            html += QObject::tr("<b>Protection</b>: off (closest %1 mm), the learner chooses<br>")
                        .arg(minimum);
        else
            html += QObject::tr(
                        "<b>Protection</b>: closest %1 mm \u2265 %2 mm, the learner chooses<br>")
                        .arg(minimum)
                        .arg(p.protectMm);
        QString how;
        if (p.policy != PolicyKind::Learned)
            how = policyText(p.policy);
        else if (p.exploration != ExplorationKind::Boltzmann)
            how = QObject::tr("\u03B5-greedy, \u03B5 = %1").arg(setting(p.epsilon));
        else if (r.tau < 1e-3)  // the largest Q-value is certain: say so, not "3.055e-92"
            how = QObject::tr("Boltzmann, \u03C4 \u2248 0 (greedy)");
        else
            how = QObject::tr("Boltzmann, \u03C4 = %1").arg(QLocale().toString(r.tau, 'g', 4));
        html +=
            QObject::tr(
                "<b>Probabilities</b>: P(L) = %1 &nbsp; P(R) = %2 &nbsp; P(F) = %3 &nbsp;(%4)<br>")
                .arg(valueText(d.probabilities[0], 3), valueText(d.probabilities[1], 3),
                     valueText(d.probabilities[2], 3), how);
    }
    html += QObject::tr("<b>Action</b>: %1%2<br>")
                .arg(actionName(r.action, p),
                     r.has(StepRecord::kCollided)
                         ? QObject::tr(" &mdash; <span style='color:#c00'>collision</span>")
                         : QString());
    const int nextMinimum =
        std::min({r.nextReadingsMm[0], r.nextReadingsMm[1], r.nextReadingsMm[2]});
    html +=
        QObject::tr(
            "<b>After</b>: left %1, right %2, front %3 \u2192 s' = %4; closest %5 mm %6 %7 mm: "
            "<b>%8</b><br>")
            .arg(r.nextReadingsMm[0])
            .arg(r.nextReadingsMm[1])
            .arg(r.nextReadingsMm[2])
            .arg(label(encoder, r.nextState))
            .arg(nextMinimum)
            .arg(r.has(StepRecord::kSubHealth) ? "&lt;" : "\u2265")
            .arg(p.subHealthMm)
            .arg(r.has(StepRecord::kSubHealth) ? QObject::tr("sub-health") : QObject::tr("health"));
    if (!r.has(StepRecord::kProtection))
        html += QObject::tr("<b>Reward</b>: R<sub>%1</sub>(%2, %3) = %4<br>")
                    .arg(r.has(StepRecord::kSubHealth) ? QObject::tr("sub-health")
                                                       : QObject::tr("health"),
                         QString::fromStdString(stateVectorText(
                             std::string(kRankStateLabels[static_cast<std::size_t>(d.rankState)]))),
                         QString::fromUtf8(actionLetter(r.action).data()), setting(r.reward));
    html += QObject::tr("<b>Update</b>: %1")
                .arg(updateFormula(d, encoder, features, p)
                         .toHtmlEscaped()
                         .replace("\n  ", "<br>&nbsp;&nbsp;")
                         .replace("\n", "<br>"));
    if (d.terminated)
        html += QObject::tr(
            "<br><span style='color:#080'><b>Reached the exit</b> (no bootstrap)</span>");
    else if (d.truncated)
        html += QObject::tr("<br><span style='color:#a60'><b>Step limit reached</b></span>");
    return html;
}

}  // namespace qnav
