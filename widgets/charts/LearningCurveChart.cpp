#include "widgets/charts/LearningCurveChart.h"

#include "widgets/charts/AxisRange.h"
#include "widgets/charts/HistorySeries.h"

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace qnav {

LearningCurveChart::LearningCurveChart(QObject* parent) : HistoryChart(figureTitle(), parent) {
    QChart* c = chart();
    auto* x = makeValueAxis(tr("episode"));
    auto* y = makeValueAxis(tr("steps in the episode"));
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(y, Qt::AlignLeft);
    curve_ = new QLineSeries;
    curve_->setName(tr("steps"));
    curve_->setPen(QPen(QColor(90, 90, 90), 1.5));
    escaped_ = new QScatterSeries;
    escaped_->setName(tr("escaped"));
    escaped_->setColor(QColor(40, 170, 80));
    escaped_->setMarkerSize(9);
    failed_ = new QScatterSeries;
    failed_->setName(tr("step limit"));
    failed_->setColor(QColor(210, 50, 40));
    failed_->setMarkerSize(9);
    for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{curve_, escaped_, failed_})
        attach(c, s, x, y);
    x->setTickType(QValueAxis::TicksDynamic);
    x->setTickInterval(1);
    makeLegendToggleable(c);
}

QString LearningCurveChart::figureTitle() {
    return tr("Learning curve: steps per episode");
}

void LearningCurveChart::update(const HistorySeries& series, const ValueRows&) {
    // Every episode while they are few; then each bucket's shortest and longest (EpisodeOutcomes).
    QList<QPointF> all, escaped, failed;
    for (const EpisodePoint& e : series.episodes().points()) {
        const QPointF p(e.episode, e.steps);
        all.append(p);
        (e.escaped ? escaped : failed).append(p);
    }
    curve_->replace(all);
    escaped_->replace(escaped);
    failed_->replace(failed);
    const double episodes = std::max<double>(1.0, static_cast<double>(series.episodes().count()));
    QValueAxis* x = valueAxis(Qt::Horizontal);
    x->setRange(0.5, episodes + 0.5);
    x->setTickInterval(std::max(1.0, std::ceil(episodes / 10.0)));
    // From 0 up (growing: no margin below, so the axis never shows negative step counts).
    applyAxisRange(valueAxis(Qt::Vertical), 0, std::max(1, series.episodes().mostSteps()), true);
}

double LearningCurveChart::cursorX(double /*stepNumber*/, int episode) const {
    return episode;
}

}  // namespace qnav
