#include "widgets/panels/ChartsPanel.h"

#include "widgets/text/ValueRowText.h"

#include "core/learning/ValueRows.h"
#include "widgets/charts/ActionValueToggleGrid.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/StepRangeChartView.h"

#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace qnav {

ChartsPanel::ChartsPanel(RowsSource rows, QWidget* parent)
    : QTabWidget(parent), rows_(std::move(rows)), charts_(new HistoryCharts(this)) {
    setObjectName("chartTabs");
    const std::array<QString, 5> tabNames{tr("All Q-values"), tr("Chosen states"), tr("Actions"),
                                          tr("Learning curve"), tr("tau and reward")};
    for (int f = 0; f < HistoryCharts::kFigureCount; ++f) {
        const auto figure = static_cast<HistoryCharts::Figure>(f);
        // Charts over steps zoom into a dragged step range; the learning curve is per episode.
        QChartView* chartView = nullptr;
        if (figure == HistoryCharts::Figure::LearningCurve) {
            chartView = new QChartView(charts_->chart(figure));
        } else {
            auto* steps = new StepRangeChartView(charts_->chart(figure));
            connect(steps, &StepRangeChartView::stepRangeChosen, this,
                    &ChartsPanel::stepRangeChosen);
            connect(steps, &StepRangeChartView::wholeRunRequested, this,
                    &ChartsPanel::wholeRunRequested);
            chartView = steps;
        }
        chartView->setRenderHint(QPainter::Antialiasing);
        views_[static_cast<std::size_t>(f)] = chartView;
        QWidget* page = figure == HistoryCharts::Figure::AllQValues ? allActionValuesPage(chartView)
                        : figure == HistoryCharts::Figure::StateQValues
                            ? chosenStatesPage(chartView)
                            : chartView;
        addTab(page, tabNames[static_cast<std::size_t>(f)]);
    }
    zoomButton_ = new QToolButton;
    zoomButton_->setObjectName("chartZoomButton");
    zoomButton_->setToolTip(
        tr("The step charts show part of the run; click (or right-click a "
           "chart) for the whole run"));
    zoomButton_->setStyleSheet("QToolButton { background: #fff2c0; }");
    connect(zoomButton_, &QToolButton::clicked, this, &ChartsPanel::wholeRunRequested);
    setCornerWidget(zoomButton_, Qt::TopRightCorner);
    zoomButton_->hide();
}

void ChartsPanel::showFigure(HistoryCharts::Figure figure) {
    setCurrentIndex(static_cast<int>(figure));  // one tab per figure, in the enum's order
}

HistoryCharts::Figure ChartsPanel::currentFigure() const {
    return static_cast<HistoryCharts::Figure>(currentIndex());
}

void ChartsPanel::showZoom(bool zoomed, qulonglong firstStep, qulonglong lastStep) {
    zoomButton_->setText(
        tr("Zoomed: steps %1 to %2 \u00B7 whole run").arg(firstStep).arg(lastStep));
    zoomButton_->setVisible(zoomed);
}

QWidget* ChartsPanel::allActionValuesPage(QChartView* view) {
    // Fig. 10 with its legend as a grid of check boxes beside it.
    auto* page = new QWidget;
    auto* row = new QHBoxLayout(page);
    row->setContentsMargins(0, 0, 0, 0);
    auto* toggles = new ActionValueToggleGrid(charts_->allActionValuesChart());
    row->addWidget(view, 1);
    row->addWidget(toggles);
    connect(charts_->allActionValuesChart(), &AllActionValuesChart::linesRebuilt, toggles,
            [this, toggles] { toggles->rebuild(rows_()); });
    return page;
}

QWidget* ChartsPanel::chosenStatesPage(QChartView* view) {
    // Fig. 11 with a choice of the two states it follows.
    auto* page = new QWidget;
    auto* column = new QVBoxLayout(page);
    column->setContentsMargins(0, 0, 0, 0);
    auto* pickers = new QHBoxLayout;
    auto* pickersLabel = new QLabel(tr("States:"));
    pickers->addWidget(pickersLabel);
    std::array<QComboBox*, 2> boxes{new QComboBox, new QComboBox};
    for (QComboBox* box : boxes) {
        box->setObjectName("chosenStateBox");
        pickers->addWidget(box);
    }
    pickers->addStretch(1);
    column->addLayout(pickers);
    column->addWidget(view, 1);
    ChosenStatesChart* chart = charts_->chosenStatesChart();
    auto fill = [this, boxes, chart, pickersLabel] {
        const ValueRows rows = rows_();
        pickersLabel->setText(rows.areStates() ? tr("States:") : tr("Features:"));
        const auto chosen = chart->chosenStates();
        for (std::size_t k = 0; k < boxes.size(); ++k) {
            const QSignalBlocker block(boxes[k]);
            boxes[k]->clear();
            for (int s = 0; s < rows.count(); ++s)
                boxes[k]->addItem(valueRowLabel(rows, s), s);
            if (k < chosen.size())
                boxes[k]->setCurrentIndex(chosen[k]);
        }
    };
    fill();
    // The states' labels follow the encoding.
    connect(charts_->allActionValuesChart(), &AllActionValuesChart::linesRebuilt, this, fill);
    for (QComboBox* box : boxes)
        connect(box, &QComboBox::currentIndexChanged, this, [this, boxes, chart] {
            chart->setChosenStates(
                {boxes[0]->currentData().toInt(), boxes[1]->currentData().toInt()});
            emit chosenStatesChanged();
        });
    return page;
}

QChartView* ChartsPanel::view(HistoryCharts::Figure figure) const {
    return views_[static_cast<std::size_t>(figure)];
}

unsigned ChartsPanel::visibleFigures() const {
    return isVisible()
               ? HistoryCharts::figureBit(static_cast<HistoryCharts::Figure>(currentIndex()))
               : 0u;
}

}  // namespace qnav
