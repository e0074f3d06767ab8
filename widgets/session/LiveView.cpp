#include "widgets/session/LiveView.h"

#include "core/runner/QTableCursor.h"
#include "core/runner/StepReplay.h"
#include "widgets/panels/ActionValueTableModel.h"
#include "widgets/panels/DecisionText.h"
#include "widgets/scene/MazeScene.h"
#include "widgets/session/SimulationController.h"

#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTextBrowser>

#include <algorithm>
#include <cmath>

namespace qnav {

LiveView::LiveView(const Parts& parts, QObject* parent) : QObject(parent), parts_(parts) {
    SimulationController* c = parts_.controller;
    connect(c, &SimulationController::frameAdvanced, this, &LiveView::onFrame);
    connect(c, &SimulationController::stepped, this, &LiveView::onStepped);
    connect(c, &SimulationController::learningReset, this, &LiveView::onReset);
    connect(c, &SimulationController::mazeChanged, this, [this] {
        parts_.scene->setMaze(parts_.controller->maze());
        onReset();
    });
    connect(c, &SimulationController::paramsChanged, this, [this] { updateTables(); });
    connect(c, &SimulationController::runningChanged, this, [this](bool running) {
        if (running)
            goLive();
        refreshCharts(true);
        updateStatus();  // no decisions per second when paused
        updateRunIndicator();
    });
    connect(c, &SimulationController::speedChanged, this, [this] { updateRunIndicator(); });
    connect(c, &SimulationController::message, this, &LiveView::showMessage);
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
    if (parts_.timeline) {
        connect(parts_.timeline, &QSlider::sliderMoved, this, &LiveView::showStep);
        connect(parts_.timeline, &QSlider::actionTriggered, this, [this](int) {
            // Keyboard and page clicks on the slider scrub too.
            QMetaObject::invokeMethod(
                this,
                [this] {
                    if (!parts_.timeline->isSliderDown())
                        showStep(parts_.timeline->value());
                },
                Qt::QueuedConnection);
        });
    }
    if (parts_.liveButton)
        connect(parts_.liveButton, &QPushButton::clicked, this, &LiveView::goLive);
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

LiveView::~LiveView() = default;

QString LiveView::messageText() const {
    return parts_.message && !parts_.message->isHidden() ? parts_.message->text() : QString();
}

void LiveView::showMessage(const QString& text) {
    if (!parts_.message)
        return;
    parts_.message->setText(text);
    parts_.message->setVisible(!text.isEmpty());
    messageTimer_->start();
}

void LiveView::updateRunIndicator() {
    if (!parts_.runIndicator)
        return;
    const auto* c = parts_.controller;
    QString text, style;
    if (scrubbing()) {
        text = tr("\u25C0\u25C0 Replaying step %1").arg(scrubIndex_ + 1);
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

void LiveView::runKey() {
    if (scrubbing()) {
        const int shown = scrubIndex_ + 1;
        goLive();
        showMessage(tr("Left the replay of step %1: back to live, running").arg(shown));
    }
    parts_.controller->toggleRun();
}

void LiveView::stepKey() {
    if (!scrubbing()) {
        parts_.controller->stepOnce();
        return;
    }
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (scrubIndex_ + 1 < size) {
        showStep(scrubIndex_ + 1);
        return;
    }
    goLive();
    showMessage(tr("That was the last recorded step: back to live; N makes the next decision"));
}

void LiveView::previousStep() {
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (size == 0)
        return;
    showStep(scrubbing() ? std::max(0, scrubIndex_ - 1) : size - 1);
}

void LiveView::nextStep() {
    if (!scrubbing())
        return;
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (scrubIndex_ + 1 < size)
        showStep(scrubIndex_ + 1);
    else
        goLive();
}

void LiveView::setShowTrail(bool on) {
    showTrail_ = on;
    parts_.scene->trail()->setVisible(on);
}

void LiveView::refreshAll() {
    updateRobot();
    updateTrail();
    updateTables();
    updateStatus();
    updateTimeline();
    refreshCharts(true);
}

void LiveView::showStepRange(double firstStep, double lastStep) {
    if (!(lastStep > firstStep) || firstStep < 0.0)
        return;
    // Steps are 1-based on the axis; the window holds 0-based indices [first, last).
    const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(firstStep) - 1.0));
    const auto last = static_cast<std::size_t>(std::ceil(lastStep));
    series_.setStepWindow(first, std::max(first + 2, last));
    refreshCharts(true);
    emit stepWindowChanged(true, first + 1, std::max(first + 2, last));
}

void LiveView::showWholeRun() {
    series_.clearStepWindow();
    refreshCharts(true);
    emit stepWindowChanged(false, 0, 0);
}

void LiveView::onReset() {
    scrubIndex_ = -1;
    replay_.reset();
    replaySource_ = nullptr;
    if (parts_.charts)
        parts_.charts->setCursor(std::nullopt);
    series_.clearStepWindow();
    emit stepWindowChanged(false, 0, 0);
    series_.clear();
    trailEpisode_ = static_cast<std::size_t>(-1);
    parts_.scene->trail()->clear();
    refreshAll();
}

void LiveView::showLiveDecision() {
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
    parts_.decisionText->setHtml(decisionHtml(c->lastDecision(), c->lastDecisionScan(),
                                              sim.encoder(), c->params(), episode.episode,
                                              static_cast<int>(episode.stepCount)));
}

void LiveView::onFrame() {
    if (scrubbing())
        return;
    updateRobot();
    updateTrail();
}

void LiveView::onStepped() {
    if (scrubbing())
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
    updateTimeline();
    // Single steps by hand refresh at once; running leaves it to the chart timer.
    if (!parts_.controller->isRunning())
        refreshCharts(true);
}

void LiveView::updateRobot() {
    const auto* c = parts_.controller;
    RobotSnapshot snapshot;
    const SimulationParams& p = c->params();
    snapshot.subHealthMm = p.subHealthMm;
    snapshot.protectMm = p.protectMm;
    snapshot.sonarRays = p.sonarRays;
    if (scrubbing()) {
        const auto& step = c->simulation().history().steps()[static_cast<std::size_t>(scrubIndex_)];
        snapshot.pose = {{step.xM, step.yM}, degToRad(step.headingDeg)};
        // The scan the decision was taken from, noise and all, when the run can re-create it.
        const auto replayed = replayedStep();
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

void LiveView::updateTrail() {
    if (!showTrail_)
        return;
    const auto& history = parts_.controller->simulation().history();
    if (history.episodes().empty()) {
        parts_.scene->trail()->clear();
        return;
    }
    // The episode to show: the scrubbed step's, or the latest.
    const std::size_t episodeIndex =
        scrubbing() ? history.episodeOfStep(static_cast<std::size_t>(scrubIndex_))
                    : history.episodes().size() - 1;
    const auto& episode = history.episodes()[episodeIndex];
    const std::size_t shown = scrubbing()
                                  ? static_cast<std::size_t>(scrubIndex_) - episode.firstStep + 1
                                  : episode.stepCount;
    if (episodeIndex != trailEpisode_ || shown < trailSteps_ || scrubbing()) {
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

void LiveView::updateTables() {
    const auto* c = parts_.controller;
    const auto& sim = c->simulation();
    ActionValueSnapshot snapshot;
    if (scrubbing()) {
        const QTable q =
            QTableCursor::tableAfter(sim.history(), static_cast<std::size_t>(scrubIndex_));
        const auto& step = sim.history().steps()[static_cast<std::size_t>(scrubIndex_)];
        snapshot = makeActionValueSnapshot(q, sim.encoder(), c->params(), step.tau, step.state);
    } else {
        const int current = sim.currentState();
        snapshot =
            makeActionValueSnapshot(sim.qTable(), sim.encoder(), c->params(), sim.tau(), current);
    }
    // The state's row on the robot, from the same snapshot as the Q-table: one moment.
    PolicyOverlayValues policy;
    if (snapshot.currentState >= 0 && snapshot.currentState < snapshot.stateLabels.size()) {
        policy.known = true;
        policy.stateLabel = snapshot.stateLabels[snapshot.currentState];
        const auto row = snapshot.q.row(snapshot.currentState);
        std::copy(row.begin(), row.end(), policy.q.begin());
    }
    parts_.scene->setPolicy(policy);
    parts_.actionValueModel->setSnapshot(std::move(snapshot));
}

void LiveView::updateStatus() {
    if (!parts_.status)
        return;
    const auto* c = parts_.controller;
    const auto& sim = c->simulation();
    updateRunIndicator();
    if (scrubbing()) {
        // Everything about the replayed step, nothing of the live one.
        const auto index = static_cast<std::size_t>(scrubIndex_);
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

void LiveView::updateTimeline() {
    if (!parts_.timeline)
        return;
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    const QSignalBlocker block(parts_.timeline);
    parts_.timeline->setRange(0, std::max(0, size - 1));
    parts_.timeline->setEnabled(size > 0);
    if (!scrubbing())
        parts_.timeline->setValue(std::max(0, size - 1));
    if (parts_.liveButton)
        parts_.liveButton->setEnabled(scrubbing());
    if (parts_.timelineLabel)
        parts_.timelineLabel->setText(scrubbing()
                                          ? tr("step %1 / %2").arg(scrubIndex_ + 1).arg(size)
                                          : tr("live \u00B7 %1 steps").arg(size));
}

void LiveView::refreshCharts(bool force) {
    if (!parts_.charts)
        return;
    if (!force && chartClock_.elapsed() < kChartRefreshMs)
        return;
    const auto& sim = parts_.controller->simulation();
    series_.consume(sim.history(), sim.encoder().stateCount());
    const unsigned figures =
        parts_.visibleFigures ? parts_.visibleFigures() : HistoryCharts::kAllFigures;
    parts_.charts->update(series_, sim.encoder(), figures);
    chartClock_.restart();
    emit chartsRefreshed();
    // Whatever the readers brought back into memory of the old steps and episodes goes out
    // again (the history's memory budget; a system call each, nothing when there is no budget).
    parts_.controller->evictOldHistory();
}

void LiveView::showStep(int index) {
    const auto& history = parts_.controller->simulation().history();
    if (index < 0 || static_cast<std::size_t>(index) >= history.size())
        return;
    parts_.controller->pause();
    scrubIndex_ = index;
    updateRobot();
    updateTrail();
    updateTables();
    updateStatus();
    updateTimeline();
    showReplayedDecision();
    if (parts_.charts) {
        const std::size_t episode = history.episodeOfStep(static_cast<std::size_t>(index));
        parts_.charts->setCursor(
            std::make_pair(static_cast<double>(index + 1), history.episodes()[episode].episode));
    }
}

std::optional<ReplayedStep> LiveView::replayedStep() {
    if (!scrubbing())
        return std::nullopt;
    const Simulation& sim = parts_.controller->simulation();
    if (!replay_ || replaySource_ != &sim) {
        replay_ = std::make_unique<StepReplay>(sim);
        replaySource_ = &sim;
    }
    return replay_->at(static_cast<std::size_t>(scrubIndex_));
}

void LiveView::showReplayedDecision() {
    if (!parts_.decisionText)
        return;
    const auto replayed = replayedStep();
    if (!replayed) {
        parts_.decisionText->setHtml(
            tr("<i>Step %1 cannot be re-created here (the run was restored without the steps "
               "before it).</i>")
                .arg(scrubIndex_ + 1));
        return;
    }
    parts_.decisionText->setHtml(
        tr("<p style=\"background:#ffe0b0\"><b>Replaying</b> step %1 of the run</p>")
            .arg(scrubIndex_ + 1) +
        decisionHtml(replayed->detail, replayed->scanBefore,
                     parts_.controller->simulation().encoder(), replayed->params, replayed->episode,
                     static_cast<int>(replayed->stepInEpisode)));
}

void LiveView::goLive() {
    if (!scrubbing())
        return;
    scrubIndex_ = -1;
    trailEpisode_ = static_cast<std::size_t>(-1);
    if (parts_.charts)
        parts_.charts->setCursor(std::nullopt);
    showLiveDecision();
    refreshAll();
}

}  // namespace qnav
