#include "widgets/session/SimulationController.h"

#include "core/runner/StepReplay.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace qnav {

const std::vector<double>& SimulationController::speeds() {
    static const std::vector<double> values{0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 50.0, 0.0};
    return values;
}

QString SimulationController::speedLabel(int index) {
    const double s = speeds().at(static_cast<std::size_t>(index));
    if (s == 0.0)
        return tr("as fast as possible");
    return tr("%L1\u00D7 real time").arg(s);
}

QString SimulationController::speedChoicesText() {
    QStringList multiples;
    for (double s : speeds())
        if (s != 0.0)
            multiples << QString::number(s);
    return multiples.join(", ") + " or max";
}

int SimulationController::speedIndexOf(const QString& text) {
    bool isNumber = false;
    const double number = text.toDouble(&isNumber);
    for (std::size_t i = 0; i < speeds().size(); ++i)
        if (speeds()[i] == 0.0 ? text == "max" : (isNumber && number == speeds()[i]))
            return static_cast<int>(i);
    return -1;
}

SimulationController::SimulationController(QObject* parent) : QObject(parent) {
    frameTimer_.setTimerType(Qt::PreciseTimer);
    frameTimer_.setInterval(kFrameIntervalMs);
    connect(&frameTimer_, &QTimer::timeout, this, &SimulationController::onFrameTimer);
    adoptSimulation(std::make_unique<Simulation>(maze_, params_));
}

SimulationController::~SimulationController() = default;

void SimulationController::clearRunCounters() {
    escapes_ = 0;
}

void SimulationController::setHistoryMemoryBudget(std::size_t residentBytes,
                                                  const QString& directory,
                                                  std::size_t storeBytes) {
    historyBudgetBytes_ = residentBytes;
    historyStoreBytes_ = storeBytes;
    historyStoreDirectory_ = directory;
    applyHistoryBudget(*simulation_);
}

void SimulationController::prepareHistory(History& history) const {
    if (historyBudgetBytes_ == 0)
        return;
    history.keepResidentWithin(historyBudgetBytes_, historyStoreDirectory_.toStdString(),
                               historyStoreBytes_);
}

void SimulationController::applyHistoryBudget(Simulation& simulation) {
    if (historyBudgetBytes_ == 0)
        return;
    try {
        simulation.keepHistoryResidentWithin(
            historyBudgetBytes_, historyStoreDirectory_.toStdString(), historyStoreBytes_);
    } catch (const std::exception& e) {
        // Nothing lost: the history stays in memory, as without a budget.
        emit message(tr("The run's history stays in memory: %1").arg(QString::fromUtf8(e.what())));
    }
}

void SimulationController::adoptSimulation(std::unique_ptr<Simulation> next) {
    next->setScanRear(true);
    applyHistoryBudget(*next);
    simulation_ = std::move(next);
    clearAnimation();
}

void SimulationController::clearAnimation() {
    substepPoses_.clear();
    substepCursor_ = 0;
    pendingSimSeconds_ = 0.0;
    hasDecision_ = false;
}

void SimulationController::announceRestart(bool learningToo) {
    if (learningToo)
        emit learningReset();
    emit stepped();
    emit frameAdvanced();
}

void SimulationController::setMaze(const Maze& maze, const QString& path) {
    auto next = std::make_unique<Simulation>(maze, params_);  // throws before anything changes
    pause();
    maze_ = maze;
    mazePath_ = path;
    adoptSimulation(std::move(next));
    clearRunCounters();
    emit mazeChanged();
    announceRestart(true);
}

void SimulationController::replaceMazeKeepingLearning(const Maze& maze, const QString& path) {
    auto next = std::make_unique<Simulation>(maze, params_);  // throws before anything changes
    next->setQTable(simulation_->qTable());
    next->setTau(simulation_->tau());
    maze_ = maze;
    mazePath_ = path;
    adoptSimulation(std::move(next));
    emit mazeChanged();
    // The history starts afresh with the new simulation, so the views reset theirs too.
    announceRestart(true);
    emit message(
        tr("Episode restarts on the edited maze; the Q-table is kept (Reset learning clears it)"));
}

void SimulationController::adoptSavedRun(const Maze& maze, const QString& path,
                                         const SimulationParams& params,
                                         std::unique_ptr<Simulation> run) {
    pause();
    maze_ = maze;
    mazePath_ = path;
    params_ = params;
    adoptSimulation(std::move(run));
    // The escapes of the run as saved (the status bar's count, as the learning curve has them).
    const auto& history = simulation_->history();
    escapes_ = static_cast<int>(std::count_if(history.episodes().begin(), history.episodes().end(),
                                              [](const EpisodeRecord& e) { return e.escaped; }));
    // "This step" explains the last step made, as it did when the run was saved.
    if (history.size() > 0)
        if (auto last = StepReplay(*simulation_).at(history.size() - 1)) {
            lastDecision_ = last->detail;
            lastDecisionScan_ = last->scanBefore;
            hasDecision_ = true;
        }
    emit paramsChanged();
    emit mazeChanged();
    announceRestart(true);
    emit savedRunAdopted();
}

void SimulationController::setParams(const SimulationParams& params) {
    params_ = params;
    simulation_->updateParams(params);
    emit paramsChanged();
}

std::vector<const ParamSpec*> SimulationController::pendingKeys(ParamTiming timing) const {
    switch (timing) {
        case ParamTiming::Now:
            return {};
        case ParamTiming::NextEpisode:
            return changedKeys(simulation_->episodeParams(), params_, timing);
        case ParamTiming::AfterReset:
            return changedKeys(simulation_->learningRunParams(), params_, timing);
    }
    return {};
}

void SimulationController::setRunBlocker(const QString& reason) {
    runBlocker_ = reason;
    if (!reason.isEmpty())
        pause();
}

bool SimulationController::historyFull() const {
    return simulation_->history().storeFull();
}

QString SimulationController::historyFullText() const {
    return tr("the run's history is full (%L1 steps): save the experiment, or Reset learning to "
              "start afresh")
        .arg(static_cast<qulonglong>(simulation_->history().size()));
}

void SimulationController::run() {
    if (running_)
        return;
    if (historyFull()) {
        emit message(tr("Cannot run: %1").arg(historyFullText()));
        emit runRefused();
        return;
    }
    if (!runBlocker_.isEmpty()) {
        emit message(tr("Cannot run: %1").arg(runBlocker_));
        emit runRefused();
        return;
    }
    running_ = true;
    frameClock_.start();
    rateClock_.start();
    decisionsThisSecond_ = 0;
    frameTimer_.start();
    emit runningChanged(true);
}

void SimulationController::pause() {
    if (!running_)
        return;
    running_ = false;
    frameTimer_.stop();
    decisionsPerSecond_ = 0.0;
    emit runningChanged(false);
}

void SimulationController::toggleRun() {
    running_ ? pause() : run();
}

void SimulationController::stepOnce() {
    if (!runBlocker_.isEmpty()) {
        emit message(tr("Cannot step: %1").arg(runBlocker_));
        return;
    }
    pause();
    substepPoses_.clear();
    substepCursor_ = 0;
    decide(false);
    emit stepped();
    emit frameAdvanced();
}

void SimulationController::runSteps(int count) {
    substepPoses_.clear();
    substepCursor_ = 0;
    for (int i = 0; i < count; ++i)
        if (!decide(false))
            break;  // the episodes are done (see pauseAtEpisodeEnd)
    emit stepped();
    emit frameAdvanced();
}

void SimulationController::resetEpisode() {
    simulation_->restartEpisode();
    clearAnimation();
    announceRestart(false);
}

void SimulationController::resetLearning() {
    pause();
    simulation_->updateParams(params_);
    simulation_->resetLearning();
    clearAnimation();
    clearRunCounters();
    announceRestart(true);
}

void SimulationController::setSpeedIndex(int index) {
    index = std::clamp(index, 0, static_cast<int>(speeds().size()) - 1);
    if (index == speedIndex_)
        return;
    speedIndex_ = index;
    emit speedChanged(index);
}

bool SimulationController::animatingMove() const {
    return !substepPoses_.empty() && substepCursor_ < substepPoses_.size();
}

SonarScan SimulationController::displayScan() const {
    if (animatingMove())
        return simulation_->idealScanAt(displayPose());
    return simulation_->currentScan();
}

Pose2 SimulationController::displayPose() const {
    if (substepCursor_ > 0 && substepCursor_ <= substepPoses_.size())
        return substepPoses_[substepCursor_ - 1];
    if (!substepPoses_.empty() && substepCursor_ == 0 && hasDecision_) {
        const auto& r = lastDecision_.record;
        return {{r.xM, r.yM}, degToRad(r.headingDeg)};
    }
    return simulation_->robotPose();
}

bool SimulationController::decide(bool animate) {
    if (animate) {
        substepPoses_.clear();
        substepCursor_ = 0;
    }
    auto recordPose = [this](const Pose2& pose) { substepPoses_.push_back(pose); };
    // Start the next episode first, so that the scan kept is the one the decision uses.
    // The next episode begins as the step would begin it, without an input in the journal (a
    // long run's journal would grow by one an episode).
    simulation_->beginNextEpisode();
    lastDecisionScan_ = simulation_->currentScan();
    if (animate)
        simulation_->step(recordPose, &lastDecision_);
    else
        simulation_->step({}, &lastDecision_);
    hasDecision_ = true;
    ++decisionsThisSecond_;
    if (historyFull()) {
        // Bounded: no more memory, no more disk. Nothing recorded is lost.
        pause();
        emit message(tr("Paused: %1").arg(historyFullText()));
        return false;
    }
    if (lastDecision_.terminated || lastDecision_.truncated) {
        if (lastDecision_.terminated)
            ++escapes_;
        const auto& episode = simulation_->history().episodes().back();
        emit episodeFinished(episode.episode, episode.escaped, static_cast<int>(episode.stepCount));
        const bool pausing = pauseAtEpisodeEnd_ && simulation_->episodeNumber() >= params_.episodes;
        announceEpisodeEnd(pausing);
        if (pausing)
            return false;
    }
    return true;
}

void SimulationController::announceEpisodeEnd(bool pausing) {
    const auto& episode = simulation_->history().episodes().back();
    const QString how =
        episode.escaped
            ? tr("Episode %1: escaped in %2 steps.").arg(episode.episode).arg(episode.stepCount)
            : tr("Episode %1: step limit reached (%2 steps).")
                  .arg(episode.episode)
                  .arg(episode.stepCount);
    const QString next = pausing
                             ? tr("All %n episode(s) done; paused. Space runs episode %1.", nullptr,
                                  params_.episodes)
                                   .arg(episode.episode + 1)
                             : tr("Episode %1 begins at the next step.").arg(episode.episode + 1);
    emit message(how + " " + next);
}

void SimulationController::onFrameTimer() {
    const double wall = frameClock_.isValid() ? static_cast<double>(frameClock_.restart()) / 1000.0
                                              : kFrameIntervalMs / 1000.0;
    QElapsedTimer frame;
    frame.start();
    advanceFrame(wall);  // the views update on its signals, inside this call
    viewsUpdateMs_ =
        std::max(0.0, static_cast<double>(frame.nsecsElapsed()) / 1e6 - lastFrameWorkMs_);
}

double SimulationController::frameBudgetFor(double viewCostMs) {
    return std::clamp(kFrameTargetMs - viewCostMs, kMinFrameBudgetMs,
                      static_cast<double>(kFrameBudgetMs));
}

void SimulationController::reportRepaintMs(double milliseconds) {
    if (!(milliseconds >= 0.0))
        return;
    // A moving average, so that one slow repaint (a resize) does not stall the run for long.
    const double cost = std::min(milliseconds + viewsUpdateMs_, 100.0);
    viewCostMs_ = 0.75 * viewCostMs_ + 0.25 * cost;
}

void SimulationController::advanceFrame(double wallSeconds) {
    QElapsedTimer work;
    work.start();
    const double budgetMs = frameBudgetMs();
    auto withinBudget = [&work, budgetMs] {
        return static_cast<double>(work.nsecsElapsed()) / 1e6 < budgetMs;
    };
    const double speed = speeds().at(static_cast<std::size_t>(speedIndex_));
    bool keepRunning = true;
    int decisions = 0;
    if (speed == 0.0) {
        // As fast as possible: whole decisions until the frame's budget is spent.
        substepPoses_.clear();
        substepCursor_ = 0;
        while (keepRunning && withinBudget()) {
            keepRunning = decide(false);
            ++decisions;
        }
    } else {
        // Real-time multiples: play the sub-steps of each move at their own pace.
        const double dt = 1.0 / params_.physicsHz;
        pendingSimSeconds_ += std::min(wallSeconds, 0.1) * speed;
        while (keepRunning && pendingSimSeconds_ >= dt && withinBudget()) {
            if (substepCursor_ < substepPoses_.size()) {
                ++substepCursor_;
                pendingSimSeconds_ -= dt;
                continue;
            }
            keepRunning = decide(true);
            ++decisions;
            if (substepPoses_.empty())
                pendingSimSeconds_ -= dt;  // a move that went nowhere
        }
        if (!withinBudget())
            pendingSimSeconds_ = 0.0;  // do not owe time
    }
    lastFrameWorkMs_ = static_cast<double>(work.nsecsElapsed()) / 1e6;
    if (rateClock_.isValid() && rateClock_.elapsed() >= 1000) {
        decisionsPerSecond_ =
            decisionsThisSecond_ * 1000.0 / static_cast<double>(rateClock_.restart());
        decisionsThisSecond_ = 0;
    }
    if (decisions > 0)
        emit stepped();
    emit frameAdvanced();
    if (!keepRunning)
        pause();  // decide() has said why
}

}  // namespace qnav
