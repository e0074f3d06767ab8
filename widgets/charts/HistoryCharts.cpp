#include "widgets/charts/HistoryCharts.h"

#include "widgets/charts/ActionHistoryChart.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/LearningCurveChart.h"
#include "widgets/charts/TauRewardChart.h"

namespace qnav {

HistoryCharts::HistoryCharts(QObject* parent)
    : QObject(parent),
      allActionValues_(new AllActionValuesChart(this)),
      chosenStates_(new ChosenStatesChart(this)) {
    figures_ = {allActionValues_, chosenStates_, new ActionHistoryChart(this),
                new LearningCurveChart(this), new TauRewardChart(this)};
}

HistoryChart* HistoryCharts::figure(Figure figure) const {
    return figures_[static_cast<std::size_t>(figure)];
}

QChart* HistoryCharts::chart(Figure figure) const {
    return this->figure(figure)->chart();
}

QString HistoryCharts::figureTitle(Figure figure) {
    switch (figure) {
        case Figure::AllQValues:
            return AllActionValuesChart::figureTitle();
        case Figure::StateQValues:
            return ChosenStatesChart::figureTitle();
        case Figure::Actions:
            return ActionHistoryChart::figureTitle();
        case Figure::LearningCurve:
            return LearningCurveChart::figureTitle();
        case Figure::TauReward:
            return TauRewardChart::figureTitle();
    }
    return {};
}

QString HistoryCharts::figureFileName(Figure figure) {
    switch (figure) {
        case Figure::AllQValues:
            return QStringLiteral("fig10_q_history");
        case Figure::StateQValues:
            return QStringLiteral("fig11_q_states");
        case Figure::Actions:
            return QStringLiteral("fig9_actions");
        case Figure::LearningCurve:
            return QStringLiteral("learning_curve");
        case Figure::TauReward:
            return QStringLiteral("tau_reward");
    }
    return {};
}

void HistoryCharts::update(const HistorySeries& series, const ValueRows& rows, unsigned figures) {
    allActionValues_->buildLines(series, rows);
    chosenStates_->buildLines(series, rows);
    for (int f = 0; f < kFigureCount; ++f)
        if ((figures & figureBit(static_cast<Figure>(f))) != 0)
            figures_[static_cast<std::size_t>(f)]->update(series, rows);
    for (HistoryChart* f : figures_)
        f->placeCursor();  // the axes may have moved
}

void HistoryCharts::setCursor(std::optional<std::pair<double, int>> stepAndEpisode) {
    for (HistoryChart* f : figures_)
        f->setCursor(stepAndEpisode);
}

void HistoryCharts::setPresentationScale(double scale) {
    for (HistoryChart* f : figures_)
        f->setPresentationScale(scale);
}

int HistoryCharts::fullRedrawCount(Figure figure) const {
    return this->figure(figure)->fullRedrawCount();
}

}  // namespace qnav
