#include "widgets/charts/TauRewardChart.h"

#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>

namespace qnav {

TauRewardChart::TauRewardChart(QObject* parent) : HistoryChart(figureTitle(), parent) {
    QChart* c = chart();
    auto* x = makeValueAxis(tr("step"));
    auto* yTau = makeValueAxis(tr("tau"));
    auto* yReward = makeValueAxis(tr("reward"));
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(yTau, Qt::AlignLeft);
    c->addAxis(yReward, Qt::AlignRight);
    auto* tau = new QLineSeries;
    tau->setName(tr("tau (temperature)"));
    tau->setPen(QPen(QColor(150, 60, 170), 2));
    auto* reward = new QLineSeries;
    reward->setName(tr("reward"));
    reward->setPen(QPen(QColor(30, 140, 120, 180), 1));
    attach(c, tau, x, yTau);
    attach(c, reward, x, yReward);
    // Reward below tau: it is the noisier line.
    rewardLayer_ = new PlotLineLayer(c, x, yReward);
    rewardLayer_->setSeries({reward});
    tauLayer_ = new PlotLineLayer(c, x, yTau);
    tauLayer_->setSeries({tau});
    makeLegendToggleable(c);
}

QString TauRewardChart::figureTitle() {
    return tr("Temperature tau and reward over steps");
}

void TauRewardChart::update(const HistorySeries& series, const ValueRows&) {
    refill(*tauLayer_, {&series.tau()}, tauDrawn_, plainPoints, stepAxis(series),
           valueAxis(Qt::Vertical, 0), 0, std::max(1e-3, series.tau().maximum()));
    StepAxis sameAxis = stepAxis(series);
    sameAxis.axis = nullptr;  // fitted with tau's line
    refill(*rewardLayer_, {&series.reward()}, rewardDrawn_, plainPoints, sameAxis,
           valueAxis(Qt::Vertical, 1), std::min(0.0, series.reward().minimum()),
           std::max(0.0, series.reward().maximum()));
}

int TauRewardChart::fullRedrawCount() const {
    return tauLayer_->fullRedrawCount() + rewardLayer_->fullRedrawCount();
}

}  // namespace qnav
