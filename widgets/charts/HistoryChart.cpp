#include "widgets/charts/HistoryChart.h"

#include "widgets/charts/AxisRange.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/MinMaxDownsampler.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QChart>
#include <QGraphicsLineItem>
#include <QLegendMarker>
#include <QLocale>
#include <QPen>
#include <QValueAxis>

#include <algorithm>

namespace qnav {

namespace {

constexpr std::uint64_t kDrawnEmpty = ~std::uint64_t{0};

std::uint64_t revisionOf(const MinMaxDownsampler* source) {
    return source ? source->revision() : kDrawnEmpty;
}

}  // namespace

HistoryChart::HistoryChart(const QString& title, QObject* parent)
    : QObject(parent), chart_(new QChart) {
    chart_->setTitle(title);
    chart_->setAnimationOptions(QChart::NoAnimation);
    // Axis numbers in the user's format ("0,5" in German); exported figures keep theirs.
    chart_->setLocale(QLocale());
    chart_->setLocalizeNumbers(true);
    chart_->legend()->setAlignment(Qt::AlignRight);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    cursorItem_ = new QGraphicsLineItem(chart_);
    QPen pen(QColor(200, 40, 40, 200), 1.5, Qt::DashLine);
    pen.setCosmetic(true);
    cursorItem_->setPen(pen);
    cursorItem_->setZValue(1000);  // over the lines
    cursorItem_->hide();
    connect(chart_, &QChart::plotAreaChanged, this, [this](const QRectF& plotArea) {
        placeCursor();
        for (QAbstractAxis* axis : chart_->axes(Qt::Vertical))
            if (auto* values = qobject_cast<QValueAxis*>(axis))
                fitTickCount(values, Qt::Vertical, plotArea.height());
        for (QAbstractAxis* axis : chart_->axes(Qt::Horizontal))
            if (auto* values = qobject_cast<QValueAxis*>(axis))
                fitTickCount(values, Qt::Horizontal, plotArea.width());
    });
}

double HistoryChart::cursorX(double stepNumber, int /*episode*/) const {
    return stepNumber;
}

void HistoryChart::setCursor(std::optional<std::pair<double, int>> stepAndEpisode) {
    if (stepAndEpisode)
        cursorX_ = cursorX(stepAndEpisode->first, stepAndEpisode->second);
    else
        cursorX_.reset();
    placeCursor();
}

void HistoryChart::placeCursor() {
    if (!chart_ || !cursorItem_)
        return;
    const std::optional<QLineF> line = cursorLine();
    if (!line) {
        cursorItem_->hide();
        return;
    }
    cursorItem_->setLine(*line);
    cursorItem_->show();
}

std::optional<QLineF> HistoryChart::cursorLine() const {
    const QValueAxis* x = chart_ ? valueAxis(Qt::Horizontal) : nullptr;
    if (!cursorX_ || !x || !(x->max() > x->min()))
        return std::nullopt;
    const double fraction = (*cursorX_ - x->min()) / (x->max() - x->min());
    if (fraction < 0.0 || fraction > 1.0)
        return std::nullopt;
    const QRectF plot = chart_->plotArea();
    const double px = plot.left() + fraction * plot.width();
    return QLineF(px, plot.top(), px, plot.bottom());
}

HistoryChart::~HistoryChart() {
    // A chart shown in a view belongs to the view's scene; delete it only when nobody shows it.
    if (chart_ && !chart_->scene())
        delete chart_.data();
}

void HistoryChart::makeLegendToggleable(QChart* chart) {
    for (QLegendMarker* marker : chart->legend()->markers()) {
        QObject::disconnect(marker, &QLegendMarker::clicked, nullptr, nullptr);
        QObject::connect(marker, &QLegendMarker::clicked, chart, [marker] {
            QAbstractSeries* series = marker->series();
            series->setVisible(!series->isVisible());
            marker->setVisible(true);
            QColor label = marker->labelBrush().color();
            label.setAlphaF(series->isVisible() ? 1.0f : 0.35f);
            marker->setLabelBrush(label);
            QBrush brush = marker->brush();
            QColor c = brush.color();
            c.setAlphaF(series->isVisible() ? 1.0f : 0.25f);
            brush.setColor(c);
            marker->setBrush(brush);
        });
    }
}

void HistoryChart::setPresentationScale(double scale) {
    scale_ = scale;
    QChart* c = chart_;
    const QList<QAbstractAxis*> axes = c->axes();
    if (scale == 1.0) {
        if (!ownFonts_)
            return;  // never changed
        c->setTitleFont(ownFonts_->title);
        c->legend()->setFont(ownFonts_->legend);
        for (qsizetype i = 0; i < axes.size(); ++i) {
            axes[i]->setLabelsFont(ownFonts_->axes[static_cast<std::size_t>(i)].first);
            axes[i]->setTitleFont(ownFonts_->axes[static_cast<std::size_t>(i)].second);
        }
        ownFonts_.reset();
        return;
    }
    if (!ownFonts_) {
        Fonts own{c->titleFont(), c->legend()->font(), {}};
        for (const QAbstractAxis* axis : axes)
            own.axes.emplace_back(axis->labelsFont(), axis->titleFont());
        ownFonts_ = own;
    }
    QFont title = c->titleFont();
    title.setPointSizeF(11.0 * scale);
    title.setBold(true);
    c->setTitleFont(title);
    QFont legend = c->legend()->font();
    legend.setPointSizeF(8.5 * scale);
    c->legend()->setFont(legend);
    for (QAbstractAxis* axis : axes) {
        QFont f = axis->labelsFont();
        f.setPointSizeF(8.5 * scale);
        axis->setLabelsFont(f);
        QFont t = axis->titleFont();
        t.setPointSizeF(9.0 * scale);
        axis->setTitleFont(t);
    }
}

QValueAxis* HistoryChart::valueAxis(Qt::Orientation orientation, int which) const {
    const auto axes = chart_->axes(orientation);
    return axes.size() > which ? qobject_cast<QValueAxis*>(axes[which]) : nullptr;
}

StepAxis HistoryChart::stepAxis(const HistorySeries& series) const {
    return StepAxis::of(valueAxis(Qt::Horizontal), series);
}

QValueAxis* HistoryChart::makeValueAxis(const QString& title) {
    auto* axis = new QValueAxis;
    axis->setTitleText(title);
    axis->setLabelFormat("%.6g");
    return axis;
}

PlotLineLayer* HistoryChart::addStepLineAxes(const QString& yTitle) {
    auto* x = makeValueAxis(tr("step"));
    auto* y = makeValueAxis(yTitle);
    chart_->addAxis(x, Qt::AlignBottom);
    chart_->addAxis(y, Qt::AlignLeft);
    return new PlotLineLayer(chart_, x, y);
}

void HistoryChart::attach(QChart* chart, QAbstractSeries* series, QAbstractAxis* x,
                          QAbstractAxis* y) {
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
}

QList<QPointF> HistoryChart::plainPoints(const MinMaxDownsampler& data, double xOffset,
                                         qsizetype* stable) {
    return data.points(xOffset, stable);
}

std::vector<const MinMaxDownsampler*> HistoryChart::actionValueSources(
    const HistorySeries& series, const std::vector<std::pair<int, int>>& cells, int stateCount,
    double& lo, double& hi) {
    const bool haveData = series.stepCount() > 0 && series.stateCount() == stateCount;
    std::vector<const MinMaxDownsampler*> sources;
    for (const auto& [state, action] : cells) {
        if (!haveData) {
            sources.push_back(nullptr);
            continue;
        }
        const MinMaxDownsampler& data = series.q(state, action);
        lo = std::min(lo, data.minimum());
        hi = std::max(hi, data.maximum());
        sources.push_back(&data);
    }
    return sources;
}

void HistoryChart::refill(PlotLineLayer& layer,
                          const std::vector<const MinMaxDownsampler*>& sources,
                          std::vector<std::uint64_t>& drawn, const PointsOf& pointsOf,
                          const StepAxis& x, QValueAxis* y, double yLo, double yHi) {
    drawn.resize(layer.lineCount(), 0);
    x.fit();
    if (y && axisNeedsRange(y, yLo, yHi))
        applyAxisRange(y, yLo, yHi, false);
    for (std::size_t i = 0; i < layer.lineCount(); ++i) {
        const MinMaxDownsampler* source = i < sources.size() ? sources[i] : nullptr;
        if (drawn[i] == revisionOf(source))
            continue;
        qsizetype stable = 0;
        QList<QPointF> points = source ? pointsOf(*source, x.offset, &stable) : QList<QPointF>();
        layer.setPoints(i, std::move(points), stable, source ? source->layoutRevision() : 0);
        drawn[i] = revisionOf(source);
    }
}

}  // namespace qnav
