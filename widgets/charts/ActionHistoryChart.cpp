#include "widgets/charts/ActionHistoryChart.h"

#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QCategoryAxis>
#include <QChart>
#include <QLineSeries>
#include <QPen>

#include <algorithm>

namespace qnav {

namespace {

/// The step plot: each sample becomes a horizontal run to the next. Point k of the samples is
/// point 2k of the steps, so the first `s` samples give 2s - 1 final points.
QList<QPointF> steppedPoints(const MinMaxDownsampler& data, double xOffset, qsizetype* stable) {
    qsizetype stableSamples = 0;
    const QList<QPointF> samples = data.points(xOffset, &stableSamples);
    QList<QPointF> stepped;
    stepped.reserve(samples.size() * 2);
    for (qsizetype i = 0; i < samples.size(); ++i) {
        if (i > 0)
            stepped.append({samples[i].x(), samples[i - 1].y()});
        stepped.append(samples[i]);
    }
    *stable = std::max<qsizetype>(0, 2 * stableSamples - 1);
    return stepped;
}

}  // namespace

ActionHistoryChart::ActionHistoryChart(QObject* parent) : HistoryChart(figureTitle(), parent) {
    QChart* c = chart();
    auto* x = makeValueAxis(tr("step"));
    auto* y = new QCategoryAxis;
    y->setTitleText(tr("action"));
    y->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    y->append(tr("0 L"), 0);
    y->append(tr("1 R"), 1);
    y->append(tr("2 F"), 2);
    y->append(tr("3 Back"), 3);
    y->setRange(-0.3, 3.3);
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(y, Qt::AlignLeft);
    auto* line = new QLineSeries;
    line->setName(tr("action"));
    line->setPen(QPen(QColor(40, 80, 160), 1.2));
    attach(c, line, x, y);
    layer_ = new PlotLineLayer(c, x, y);
    layer_->setSeries({line});
    c->legend()->hide();
    makeLegendToggleable(c);
}

QString ActionHistoryChart::figureTitle() {
    return tr("Action switching history (paper Fig. 9)");
}

void ActionHistoryChart::update(const HistorySeries& series, const ValueRows&) {
    refill(*layer_, {&series.actions()}, drawn_, steppedPoints, stepAxis(series), nullptr, 0, 0);
}

int ActionHistoryChart::fullRedrawCount() const {
    return layer_->fullRedrawCount();
}

}  // namespace qnav
