#include "widgets/charts/ChosenStatesChart.h"

#include "widgets/text/ValueRowText.h"

#include "core/learning/ValueRows.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/PlotLineLayer.h"

#include <QChart>
#include <QLineSeries>
#include <QPen>
#include <QValueAxis>

#include <algorithm>

namespace qnav {

ChosenStatesChart::ChosenStatesChart(QObject* parent) : HistoryChart(figureTitle(), parent) {
    // The axes and the line layer; the lines are built when the state count is known.
    layer_ = addStepLineAxes(tr("Q value"));
    makeLegendToggleable(chart());
    chosen_ = {*rankStateFromLabel("231"), *rankStateFromLabel("213")};
}

QString ChosenStatesChart::figureTitle() {
    return tr("Q-values of chosen states (paper Fig. 11)");
}

void ChosenStatesChart::setChosenStates(std::vector<int> states) {
    chosen_ = std::move(states);
}

void ChosenStatesChart::setPresentationScale(double scale) {
    HistoryChart::setPresentationScale(scale);
    builtStateCount_ = -1;  // pens are rebuilt with the new width
}

void ChosenStatesChart::buildLines(const HistorySeries& series, const ValueRows& rows) {
    const int stateCount = series.stateCount() > 0 ? series.stateCount() : rows.count();
    std::vector<int> valid;
    for (int s : chosen_)
        if (s >= 0 && s < stateCount)
            valid.push_back(s);
    chosen_ = valid;
    if (stateCount != builtStateCount_ || builtChosen_ != chosen_)
        rebuild(rows);
    builtStateCount_ = stateCount;
}

void ChosenStatesChart::rebuild(const ValueRows& rows) {
    QChart* c = chart();
    for (QLineSeries* s : lines_) {
        c->removeSeries(s);
        delete s;
    }
    lines_.clear();
    for (int state : chosen_)
        for (int a = 0; a < 3; ++a) {
            auto* line = new QLineSeries;
            line->setName(
                QStringLiteral("%1 %2").arg(valueRowLabel(rows, state), QString("LRF")[a]));
            static const QColor actionColors[] = {QColor(31, 119, 180), QColor(214, 39, 40),
                                                  QColor(44, 160, 44)};
            // The second state in darker shades (not dashes: see
            // AllActionValuesChart::lineColor()).
            QPen pen(state == chosen_.front() ? actionColors[a] : actionColors[a].darker(170),
                     2.0 * presentationScale());
            line->setPen(pen);
            attach(c, line, valueAxis(Qt::Horizontal), valueAxis(Qt::Vertical));
            lines_.push_back(line);
        }
    layer_->setSeries(lines_);
    drawn_.assign(lines_.size(), 0);
    makeLegendToggleable(c);
    builtChosen_ = chosen_;
}

void ChosenStatesChart::update(const HistorySeries& series, const ValueRows& rows) {
    buildLines(series, rows);
    double lo = 0, hi = 0;
    std::vector<std::pair<int, int>> cells;
    for (std::size_t i = 0; i < lines_.size(); ++i)
        cells.emplace_back(chosen_[i / 3], static_cast<int>(i % 3));
    const auto sources = actionValueSources(series, cells, builtStateCount_, lo, hi);
    refill(*layer_, sources, drawn_, plainPoints, stepAxis(series), valueAxis(Qt::Vertical), lo,
           hi);
}

int ChosenStatesChart::fullRedrawCount() const {
    return layer_->fullRedrawCount();
}

}  // namespace qnav
