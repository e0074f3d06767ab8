#include "widgets/session/RunPresenter.h"

#include "core/learning/ValueRows.h"
#include "core/runner/PlaceMap.h"
#include "core/runner/QTableCursor.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/DecisionText.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/session/RunTimeline.h"
#include "widgets/session/SimulationController.h"
#include "widgets/text/ValueText.h"

#include <QLabel>
#include <QTextBrowser>

#include <algorithm>
#include <cmath>

namespace qnav {

RunPresenter::RunPresenter(const Parts& parts, QObject* parent) : QObject(parent), parts_(parts) {
    SimulationController* c = parts_.controller;
    connect(c, &SimulationController::frameAdvanced, this, &RunPresenter::onFrame);
    connect(c, &SimulationController::stepped, this, &RunPresenter::onStepped);
    RunTimeline* timeline = parts_.timeline;
    connect(timeline, &RunTimeline::runReset, this, [this](bool newMaze) {
        if (newMaze)
            parts_.scene->setMaze(parts_.controller->maze());
        onReset();
    });
    connect(timeline, &RunTimeline::shownMomentChanged, this, &RunPresenter::showMoment);
    connect(timeline, &RunTimeline::message, this, &RunPresenter::showMessage);
    connect(c, &SimulationController::paramsChanged, this, [this] { updateTables(); });
    // The timeline goes live first when the run starts (it was made first).
    connect(c, &SimulationController::runningChanged, this, [this] {
        refreshCharts(true);
        updateStatus();  // no decisions per second when paused
        updateRunIndicator();
    });
    connect(c, &SimulationController::speedChanged, this, [this] { updateRunIndicator(); });
    connect(c, &SimulationController::message, this, &RunPresenter::showMessage);
    messageTimer_ = new QTimer(this);
    messageTimer_->setSingleShot(true);
    messageTimer_->setInterval(kMessageMs);
    connect(messageTimer_, &QTimer::timeout, this, [this] {
        if (parts_.message) {
            parts_.message->clear();
            parts_.message->hide();
        }
    });
    if (parts_.message)
        parts_.message->hide();
    connect(c, &SimulationController::episodeFinished, this,
            [this] { trailEpisode_ = static_cast<std::size_t>(-1); });
    chartClock_.start();
    // Charts refresh at a bounded rate on their own timer, not inside a simulation frame, so a
    // refresh and a frame never add up in one event.
    chartTimer_ = new QTimer(this);
    chartTimer_->setInterval(kChartRefreshMs);
    connect(chartTimer_, &QTimer::timeout, this, [this] {
        if (series_.stepCount() != parts_.controller->simulation().history().size())
            refreshCharts(true);
    });
    chartTimer_->start();
    parts_.scene->setMaze(c->maze());
    onReset();
}

RunPresenter::~RunPresenter() = default;

bool RunPresenter::replaying() const {
    return parts_.timeline->replaying();
}

int RunPresenter::shownStep() const {
    return parts_.timeline->shownStep();
}

QString RunPresenter::messageText() const {
    return parts_.message && !parts_.message->isHidden() ? parts_.message->text() : QString();
}

void RunPresenter::showMessage(const QString& text) {
    if (!parts_.message)
        return;
    parts_.message->setText(text);
    parts_.message->setVisible(!text.isEmpty());
    messageTimer_->start();
}

void RunPresenter::updateRunIndicator() {
    if (!parts_.runIndicator)
        return;
    const auto* c = parts_.controller;
    QString text, style;
    if (replaying()) {
        text = tr("\u25C0\u25C0 Replaying step %1").arg(shownStep() + 1);
        style = "background: #ffe0b0; color: #5a3000;";
    } else if (c->isRunning()) {
        text = tr("\u25B6 Running, %1").arg(SimulationController::speedLabel(c->speedIndex()));
        style = "background: #c8f0c8; color: #0a4010;";
    } else {
        text = tr("\u2016 Paused");
        style = "background: #e4e4e4; color: #303030;";
    }
    parts_.runIndicator->setText(text);
    parts_.runIndicator->setStyleSheet(
        "QLabel { " + style + " padding: 1px 8px; border-radius: 3px; font-weight: bold; }");
}

void RunPresenter::setShowTrail(bool on) {
    showTrail_ = on;
    parts_.scene->trail()->setVisible(on);
}

void RunPresenter::refreshAll() {
    updateRobot();
    updateTrail();
    updateTables();
    updateStatus();
    parts_.timeline->updateSlider();
    refreshCharts(true);
}

void RunPresenter::showStepRange(double firstStep, double lastStep) {
    if (!(lastStep > firstStep) || firstStep < 0.0)
        return;
    // Steps are 1-based on the axis; the window holds 0-based indices [first, last).
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(firstStep) - 1.0));
    const auto last = static_cast<std::size_t>(std::ceil(lastStep));
    series_.setStepWindow(first, std::max(first + 2, last));
    refreshCharts(true);
    emit stepWindowChanged(true, first + 1, std::max(first + 2, last));
}

void RunPresenter::showWholeRun() {
    series_.clearStepWindow();
    refreshCharts(true);
    emit stepWindowChanged(false, 0, 0);
}

void RunPresenter::onReset() {
    if (parts_.charts)
        parts_.charts->setCursor(std::nullopt);
    series_.clearStepWindow();
    emit stepWindowChanged(false, 0, 0);
    series_.clear();
    trailEpisode_ = static_cast<std::size_t>(-1);
    parts_.scene->trail()->clear();
    refreshAll();
}

void RunPresenter::showLiveDecision() {
    if (!parts_.decisionText)
        return;
    const auto* c = parts_.controller;
    const auto& sim = c->simulation();
    if (!c->hasDecision()) {
        // A reset or a new maze: the robot has sensed at its start, nothing is decided yet.
        parts_.decisionText->setHtml(
            tr("<i>Episode %1: no decision yet. The robot senses at its start (state %2). "
               "Press Run (Space) or Step (N).</i>")
                .arg(std::max(1, sim.episodeNumber()))
                .arg(QString::fromStdString(
                    stateVectorText(sim.encoder().label(sim.currentState())))));
        return;
    }
    const auto& episode = sim.history().episodes().back();
    parts_.decisionText->setHtml(decisionHtml(
        c->lastDecision(), c->lastDecisionScan(), sim.encoder(), sim.agent().linearFeatures(),
        c->params(), episode.episode, static_cast<int>(episode.stepCount)));
}

void RunPresenter::onFrame() {
    if (replaying())
        return;
    updateRobot();
    updateTrail();
}

void RunPresenter::onStepped() {
    if (replaying())
        return;
    const auto* c = parts_.controller;
    if (c->hasDecision()) {
        const auto& r = c->lastDecision().record;
        if (r.has(StepRecord::kCollided))
            parts_.scene->robot()->flash(QColor(230, 30, 30));
        else if (r.action == Action::Backward)
            parts_.scene->robot()->flash(QColor(255, 150, 0));
    }
    showLiveDecision();
    updateTables();
    updateStatus();
    // Single steps by hand refresh at once; running leaves it to the chart timer.
    if (!parts_.controller->isRunning())
        refreshCharts(true);
}

void RunPresenter::updateRobot() {
    const auto* c = parts_.controller;
    RobotSnapshot snapshot;
    const SimulationParams& p = c->params();
    snapshot.subHealthMm = p.subHealthMm;
    snapshot.protectMm = p.protectMm;
    snapshot.sonarRays = p.sonarRays;
    if (replaying()) {
        const auto& step = c->simulation().history().steps()[static_cast<std::size_t>(shownStep())];
        snapshot.pose = {{step.xM, step.yM}, degToRad(step.headingDeg)};
        // The scan the decision was taken from, noise and all, when the run can re-create it.
        const auto replayed = parts_.timeline->replayedStep();
        snapshot.scan =
            replayed ? replayed->scanBefore : c->simulation().idealScanAt(snapshot.pose);
        // The rings show what the agent found when it decided, not the noise-free redraw.
        snapshot.subHealth = step.has(StepRecord::kSubHealthBefore);
        snapshot.protection = step.has(StepRecord::kProtectionZone);
    } else {
        snapshot.pose = c->displayPose();
        snapshot.scan = c->displayScan();
        // While a move is drawn, the zones it was decided in; then the next decision's.
        const ObservationZones zones =
            c->animatingMove() && c->hasDecision()
                ? ObservationZones{c->lastDecision().record.has(StepRecord::kSubHealthBefore),
                                   c->lastDecision().record.has(StepRecord::kProtectionZone)}
                : c->simulation().currentZones();
        snapshot.subHealth = zones.subHealth;
        snapshot.protection = zones.protectionZone;
    }
    parts_.scene->robot()->setSnapshot(snapshot);
    parts_.scene->robotMoved();
}

void RunPresenter::updateTrail() {
    if (!showTrail_)
        return;
    const auto& history = parts_.controller->simulation().history();
    if (history.episodes().empty()) {
        parts_.scene->trail()->clear();
        return;
    }
    // The episode to show: the scrubbed step's, or the latest.
    const std::size_t episodeIndex =
        replaying() ? history.episodeOfStep(static_cast<std::size_t>(shownStep()))
                    : history.episodes().size() - 1;
    const auto& episode = history.episodes()[episodeIndex];
    const std::size_t shown = replaying()
                                  ? static_cast<std::size_t>(shownStep()) - episode.firstStep + 1
                                  : episode.stepCount;
    if (episodeIndex != trailEpisode_ || shown < trailSteps_ || replaying()) {
        std::vector<QPointF> points;
        points.reserve(shown + 1);
        for (std::size_t i = 0; i < shown; ++i) {
            const auto& s = history.steps()[episode.firstStep + i];
            points.emplace_back(s.xM, s.yM);
        }
        parts_.scene->trail()->setPoints(std::move(points));
        trailEpisode_ = episodeIndex;
        trailSteps_ = shown;
    } else {
        for (std::size_t i = trailSteps_; i < shown; ++i) {
            const auto& s = history.steps()[episode.firstStep + i];
            parts_.scene->trail()->appendPoint({s.xM, s.yM});
        }
        trailSteps_ = shown;
    }
}

void RunPresenter::updateTables() {
    const auto* c = parts_.controller;
    const auto& sim = c->simulation();
    const bool linear = learnsLinearWeights(sim.agent().learner());
    const bool network = learnsNetwork(sim.agent().learner());
    ActionValueSnapshot snapshot;
    PolicyOverlayValues policy;
    std::optional<QTable> replayedValues;  ///< the table or weights after the replayed step
    if (network) {
        // A network has no table: its values at the observation shown, by the network as it is
        // now (a replayed step's network is not kept).
        const bool past = replaying();
        const GroupedDistances seen =
            past ? GroupedDistances::ofWholeMillimetres(
                       sim.history().steps()[static_cast<std::size_t>(shownStep())].readingsMm)
                 : sim.environment().observation().distances;
        const auto values = sim.agent().actionValues(sim.currentState(), seen);
        QTable row(1);
        for (int a = 0; a < kLearnedActionCount; ++a)
            row.setValue(0, static_cast<Action>(a), values[static_cast<std::size_t>(a)]);
        snapshot = makeActionValueSnapshot(row, sim.encoder(), c->params(), sim.tau(), 0);
        // One short label: a long one widened the dock, and the window past a 1024x768 screen in
        // presentation mode (German); the legend says the rest.
        snapshot.stateLabels = QStringList{QStringLiteral("o")};
        snapshot.stateLegend =
            past ? tr("DQN has no table: Q(o, a) is the network's output, as it is now, for the "
                      "observation o of the replayed step")
                 : tr("DQN has no table: Q(o, a) is the network's output for the "
                      "observation o the robot sees");
        policy.q = values;
        policy.known = true;
    } else if (replaying()) {
        // One walk of the history: the values before the replayed step, then after it.
        const auto index = static_cast<std::size_t>(shownStep());
        QTableCursor cursor(sim.history());
        if (index > 0)
            cursor.seek(index - 1);
        const QTable before = cursor.table();
        cursor.advance();
        replayedValues = cursor.table();
        const QTable& q = *replayedValues;
        const auto& step = sim.history().steps()[index];
        if (linear) {
            // The values the robot decided with there: the weights before that step's update.
            std::vector<double> phi(static_cast<std::size_t>(sim.agent().linearFeatures().count()));
            sim.agent().linearFeatures().compute(
                GroupedDistances::ofWholeMillimetres(step.readingsMm), phi);
            policy.q = linearActionValues(before.values(), phi);
            policy.known = true;
            snapshot = makeWeightsSnapshot(q, sim.agent().linearFeatures(), step.tau);
        } else {
            snapshot = makeActionValueSnapshot(q, sim.encoder(), c->params(), step.tau, step.state);
        }
    } else if (linear) {
        policy.q =
            sim.agent().actionValues(sim.currentState(), sim.environment().observation().distances);
        policy.known = true;
        snapshot = makeWeightsSnapshot(sim.qTable(), sim.agent().linearFeatures(), sim.tau());
    } else {
        const int current = sim.currentState();
        snapshot =
            makeActionValueSnapshot(sim.qTable(), sim.encoder(), c->params(), sim.tau(), current);
    }
    // The state's row on the robot, from the same snapshot as the Q-table: one moment.
    if (linear || network) {
        policy.stateLabel = tr("Q at this observation");
        policy.titleIsOwn = true;
    } else if (snapshot.currentState >= 0 && snapshot.currentState < snapshot.stateLabels.size()) {
        policy.known = true;
        policy.stateLabel = snapshot.stateLabels[snapshot.currentState];
        const auto row = snapshot.q.row(snapshot.currentState);
        std::copy(row.begin(), row.end(), policy.q.begin());
    }
    parts_.scene->setPolicy(policy);
    // With the map of states on, each state's row wears its colour on the map.
    if (placeMap_.on && placeMap_.colouring == PlaceMapItem::Colouring::States &&
        !snapshot.featureRows && isTabular(sim.agent().learner()))
        for (int s = 0; s < snapshot.q.stateCount(); ++s)
            snapshot.rowSwatches.push_back(PlaceMapItem::stateColour(s, snapshot.q.stateCount()));
    parts_.actionValueModel->setSnapshot(std::move(snapshot));
    updatePlaceMap(replayedValues ? &*replayedValues : nullptr);
}

void RunPresenter::setPlaceMap(const PlaceMapSettings& settings) {
    placeMap_ = settings;
    parts_.scene->placeMap()->setVisible(settings.on);
    placeMapClock_.invalidate();  // made again at once, running or not
    updateTables();               // the rows' colours, and the map
}

void RunPresenter::updatePlaceMap(const QTable* replayedValues) {
    if (!placeMap_.on)
        return;
    const auto* c = parts_.controller;
    if (c->isRunning() && placeMapClock_.isValid() && placeMapClock_.elapsed() < kPlaceMapRefreshMs)
        return;
    placeMapClock_.restart();
    const auto& sim = c->simulation();
    double headingRad = degToRad(placeMap_.headingDeg);
    if (placeMap_.robotHeading)
        headingRad =
            replaying()
                ? degToRad(sim.history().steps()[static_cast<std::size_t>(shownStep())].headingDeg)
                : c->displayPose().headingRad;
    PlaceMap map = placeMapOf(sim, headingRad, kPlaceMapCellM, replayedValues);
    const StateEncoder encoder = sim.encoder();
    const auto describe = [encoder](const PlaceSample& place) {
        const QString state = QString::fromStdString(stateVectorText(encoder.label(place.state)));
        return tr("State %1 here; Q(L) %2, Q(R) %3, Q(F) %4: greedy %5")
            .arg(state, valueText(place.q[0]), valueText(place.q[1]), valueText(place.q[2]),
                 QString("LRF")[place.greedyAction]);
    };
    parts_.scene->placeMap()->setMap(std::move(map), placeMap_.colouring, encoder.stateCount(),
                                     describe);
}

void RunPresenter::updateStatus() {
    if (!parts_.status)
        return;
    const auto* c = parts_.controller;
    const auto& sim = c->simulation();
    updateRunIndicator();
    if (replaying()) {
        // Everything about the replayed step, nothing of the live one.
        const auto index = static_cast<std::size_t>(shownStep());
        const auto& history = sim.history();
        const auto& step = history.steps()[index];
        const auto& episode = history.episodes()[history.episodeOfStep(index)];
        parts_.status->setText(
            tr("Replaying step %1 of %2 (episode %3 \u00B7 step %4) \u00B7 \u03C4 %L5 \u00B7 "
               "state %6 \u00B7 action %7 \u00B7 reward %L8 \u2014 Left/Right step, Live "
               "returns")
                .arg(index + 1)
                .arg(history.size())
                .arg(episode.episode)
                .arg(index - episode.firstStep + 1)
                .arg(step.tau, 0, 'f', 3)
                .arg(QString::fromStdString(stateVectorText(sim.encoder().label(step.state))))
                .arg(QString::fromUtf8(actionLetter(step.action).data()))
                .arg(step.reward));
        return;
    }
    QString text = tr("Episode %1 \u00B7 step %2 \u00B7 \u03C4 %L3")
                       .arg(std::max(1, sim.episodeNumber()))
                       .arg(sim.stepInEpisode())
                       .arg(sim.tau(), 0, 'f', 3);
    text +=
        tr(" \u00B7 state %1")
            .arg(QString::fromStdString(stateVectorText(sim.encoder().label(sim.currentState()))));
    if (c->hasDecision()) {
        const auto& r = c->lastDecision().record;
        text += tr(" \u00B7 last %1 \u00B7 reward %L2")
                    .arg(QString::fromUtf8(actionLetter(r.action).data()))
                    .arg(r.reward);
    }
    text += tr(" \u00B7 escapes %1").arg(c->escapes());
    if (c->isRunning() && c->decisionsPerSecond() > 0)
        text += tr(" \u00B7 %1 decisions/s").arg(c->decisionsPerSecond(), 0, 'f', 0);
    parts_.status->setText(text);
}

void RunPresenter::refreshCharts(bool force) {
    if (!parts_.charts)
        return;
    if (!force && chartClock_.elapsed() < kChartRefreshMs)
        return;
    const auto& sim = parts_.controller->simulation();
    const ValueRows rows = ValueRows::of(sim.agent());
    series_.consume(sim.history(), rows.count());
    const unsigned figures =
        parts_.visibleFigures ? parts_.visibleFigures() : HistoryCharts::kAllFigures;
    parts_.charts->update(series_, rows, figures);
    chartClock_.restart();
    emit chartsRefreshed();
    // Whatever the readers brought back into memory of the old steps and episodes goes out
    // again (the history's memory budget; a system call each, nothing when there is no budget).
    parts_.controller->evictOldHistory();
}

void RunPresenter::showMoment() {
    if (!replaying()) {
        trailEpisode_ = static_cast<std::size_t>(-1);
        if (parts_.charts)
            parts_.charts->setCursor(std::nullopt);
        showLiveDecision();
        refreshAll();
        return;
    }
    updateRobot();
    updateTrail();
    updateTables();
    updateStatus();
    showReplayedDecision();
    if (parts_.charts) {
        const auto& history = parts_.controller->simulation().history();
        const auto index = static_cast<std::size_t>(shownStep());
        const std::size_t episode = history.episodeOfStep(index);
        parts_.charts->setCursor(
            std::make_pair(static_cast<double>(index + 1), history.episodes()[episode].episode));
    }
}

void RunPresenter::showReplayedDecision() {
    if (!parts_.decisionText)
        return;
    const auto replayed = parts_.timeline->replayedStep();
    if (!replayed) {
        parts_.decisionText->setHtml(
            tr("<i>Step %1 cannot be re-created here (the run was restored without the steps "
               "before it).</i>")
                .arg(shownStep() + 1));
        return;
    }
    parts_.decisionText->setHtml(
        tr("<p style=\"background:#ffe0b0\"><b>Replaying</b> step %1 of the run</p>")
            .arg(shownStep() + 1) +
        decisionHtml(replayed->detail, replayed->scanBefore,
                     parts_.controller->simulation().encoder(),
                     parts_.controller->simulation().agent().linearFeatures(), replayed->params,
                     replayed->episode, static_cast<int>(replayed->stepInEpisode)));
}

}  // namespace qnav
