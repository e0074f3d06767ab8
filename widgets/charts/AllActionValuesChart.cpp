#include "widgets/charts/AllActionValuesChart.h"

#include "widgets/text/ValueRowText.h"

#include "core/learning/ValueRows.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QChart>
#include <QLegend>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>

namespace qnav {

namespace {

QColor stateColor(int state, int stateCount) {
    static const QColor palette[] = {QColor(31, 119, 180),  QColor(255, 127, 14),
                                     QColor(44, 160, 44),   QColor(214, 39, 40),
                                     QColor(148, 103, 189), QColor(140, 86, 75)};
    if (stateCount <= 6)
        return palette[state % 6];
    return QColor::fromHsvF(static_cast<float>(state) / static_cast<float>(stateCount), 0.75f,
                            0.8f);
}

}  // namespace

AllActionValuesChart::AllActionValuesChart(QObject* parent) : HistoryChart(figureTitle(), parent) {
    // The axes and the line layer; the lines are built when the state count is known.
    layer_ = addStepLineAxes(tr("Q value"));
    makeLegendToggleable(chart());
}

QString AllActionValuesChart::figureTitle() {
    return tr("All Q-values over steps (paper Fig. 10)");
}

QColor AllActionValuesChart::lineColor(int state, int action, int stateCount) {
    const QColor base = stateColor(state, stateCount);
    return action == 0 ? base.lighter(150) : (action == 1 ? base : base.darker(170));
}

void AllActionValuesChart::setPresentationScale(double scale) {
    HistoryChart::setPresentationScale(scale);
    builtStateCount_ = -1;  // pens are rebuilt with the new width
}

void AllActionValuesChart::buildLines(const HistorySeries& series, const ValueRows& rows) {
    const int stateCount = series.stateCount() > 0 ? series.stateCount() : rows.count();
    if (stateCount != builtStateCount_ || rows.areStates() != builtForStates_) {
        chart()->setTitle(rows.areStates() ? figureTitle()
                          : rows.areFeatures()
                              ? tr("Linear Q's weights over steps (Fig. 10 has a line per "
                                   "state; linear Q has features)")
                              : tr("No table of Q-values (DQN learns a network)"));
        builtForStates_ = rows.areStates();
        valueAxis(Qt::Vertical)->setTitleText(rows.areFeatures() ? tr("weight") : tr("Q value"));
        rebuild(rows, stateCount);
    }
}

void AllActionValuesChart::rebuild(const ValueRows& rows, int stateCount) {
    QChart* c = chart();
    for (QLineSeries* s : lines_) {
        c->removeSeries(s);
        delete s;
    }
    lines_.clear();
    for (int s = 0; s < stateCount; ++s)
        for (int a = 0; a < 3; ++a) {
            auto* line = new QLineSeries;
            line->setName(QStringLiteral("%1 %2").arg(valueRowLabel(rows, s), QString("LRF")[a]));
            QPen pen(lineColor(s, a, stateCount), presentationScale() > 1.0 ? 2.0 : 1.0);
            line->setPen(pen);
            attach(c, line, valueAxis(Qt::Horizontal), valueAxis(Qt::Vertical));
            lines_.push_back(line);
        }
    c->legend()->setVisible(legendVisible_ && stateCount <= 12);
    makeLegendToggleable(c);
    layer_->setSeries(lines_);
    drawn_.assign(lines_.size(), 0);
    builtStateCount_ = stateCount;
    emit linesRebuilt();
}

void AllActionValuesChart::update(const HistorySeries& series, const ValueRows& rows) {
    buildLines(series, rows);
    double lo = 0, hi = 0;
    std::vector<std::pair<int, int>> cells;
    for (int s = 0; s < builtStateCount_; ++s)
        for (int a = 0; a < 3; ++a)
            cells.emplace_back(s, a);
    const auto sources = actionValueSources(series, cells, builtStateCount_, lo, hi);
    refill(*layer_, sources, drawn_, plainPoints, stepAxis(series), valueAxis(Qt::Vertical), lo,
           hi);
}

QLineSeries* AllActionValuesChart::series(int state, int action) const {
    const std::size_t i = qTableIndex(state, action);
    return i < lines_.size() ? lines_[i] : nullptr;
}

int AllActionValuesChart::fullRedrawCount() const {
    return layer_->fullRedrawCount();
}

void AllActionValuesChart::setLegendVisible(bool on) {
    legendVisible_ = on;
    chart()->legend()->setVisible(on && builtStateCount_ <= 12);
}

}  // namespace qnav
