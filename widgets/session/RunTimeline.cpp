#include "widgets/session/RunTimeline.h"

#include "widgets/session/SimulationController.h"

#include <QLabel>
#include <QPushButton>
#include <QSlider>

#include <algorithm>

namespace qnav {

RunTimeline::RunTimeline(const Parts& parts, QObject* parent) : QObject(parent), parts_(parts) {
    SimulationController* c = parts_.controller;
    // The timeline hears of a reset before the views do, through runReset: a view never draws
    // a replayed step the reset took away.
    connect(c, &SimulationController::learningReset, this, [this] { onRunReset(false); });
    connect(c, &SimulationController::mazeChanged, this, [this] { onRunReset(true); });
    connect(c, &SimulationController::stepped, this, [this] {
        if (!replaying())
            updateSlider();
    });
    connect(c, &SimulationController::runningChanged, this, [this](bool running) {
        if (running)
            goLive();
    });
    if (parts_.slider) {
        connect(parts_.slider, &QSlider::sliderMoved, this, &RunTimeline::showStep);
        connect(parts_.slider, &QSlider::actionTriggered, this, [this](int) {
            // Keyboard and page clicks on the slider replay too, once the slider has moved.
            QMetaObject::invokeMethod(
                this,
                [this] {
                    if (!parts_.slider->isSliderDown())
                        showStep(parts_.slider->value());
                },
                Qt::QueuedConnection);
        });
    }
    if (parts_.liveButton)
        connect(parts_.liveButton, &QPushButton::clicked, this, &RunTimeline::goLive);
    updateSlider();
}

RunTimeline::~RunTimeline() = default;

void RunTimeline::onRunReset(bool newMaze) {
    shownStep_ = -1;
    replay_.reset();
    replaySource_ = nullptr;
    updateSlider();
    emit runReset(newMaze);
}

void RunTimeline::updateSlider() {
    if (!parts_.slider)
        return;
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    const QSignalBlocker block(parts_.slider);
    parts_.slider->setRange(0, std::max(0, size - 1));
    parts_.slider->setEnabled(size > 0);
    if (!replaying())
        parts_.slider->setValue(std::max(0, size - 1));
    if (parts_.liveButton)
        parts_.liveButton->setEnabled(replaying());
    if (parts_.label)
        parts_.label->setText(replaying() ? tr("step %1 / %2").arg(shownStep_ + 1).arg(size)
                                          : tr("live \u00B7 %1 steps").arg(size));
}

void RunTimeline::showStep(int index) {
    const auto& history = parts_.controller->simulation().history();
    if (index < 0 || static_cast<std::size_t>(index) >= history.size())
        return;
    parts_.controller->pause();
    shownStep_ = index;
    updateSlider();
    emit shownMomentChanged();
}

void RunTimeline::goLive() {
    if (!replaying())
        return;
    shownStep_ = -1;
    updateSlider();
    emit shownMomentChanged();
}

std::optional<ReplayedStep> RunTimeline::replayedStep() {
    if (!replaying())
        return std::nullopt;
    const Simulation& sim = parts_.controller->simulation();
    if (!replay_ || replaySource_ != &sim) {
        replay_ = std::make_unique<StepReplay>(sim);
        replaySource_ = &sim;
    }
    return replay_->at(static_cast<std::size_t>(shownStep_));
}

void RunTimeline::runKey() {
    if (replaying()) {
        const int shown = shownStep_ + 1;
        goLive();
        emit message(tr("Left the replay of step %1: back to live, running").arg(shown));
    }
    parts_.controller->toggleRun();
}

void RunTimeline::stepKey() {
    if (!replaying()) {
        parts_.controller->stepOnce();
        return;
    }
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (shownStep_ + 1 < size) {
        showStep(shownStep_ + 1);
        return;
    }
    goLive();
    emit message(tr("That was the last recorded step: back to live; N makes the next decision"));
}

void RunTimeline::previousStep() {
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (size == 0)
        return;
    showStep(replaying() ? std::max(0, shownStep_ - 1) : size - 1);
}

void RunTimeline::nextStep() {
    if (!replaying())
        return;
    const int size = static_cast<int>(parts_.controller->simulation().history().size());
    if (shownStep_ + 1 < size)
        showStep(shownStep_ + 1);
    else
        goLive();
}

}  // namespace qnav
