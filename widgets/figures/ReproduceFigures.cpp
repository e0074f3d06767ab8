#include "widgets/figures/ReproduceFigures.h"

#include "core/learning/ValueRows.h"

#include "core/common/AtomicFileSet.h"
#include "core/learning/StateEncoder.h"
#include "widgets/charts/ActionHistoryChart.h"
#include "widgets/charts/AllActionValuesChart.h"
#include "widgets/charts/ChosenStatesChart.h"
#include "widgets/charts/HistorySeries.h"
#include "widgets/charts/NiceNumbers.h"
#include "widgets/figures/FigureExport.h"
#include "widgets/figures/TrajectoryFigure.h"

#include <QDir>
#include <QFile>
#include <QLineSeries>
#include <QValueAxis>

#include <array>
#include <cmath>

#include <stdexcept>

namespace qnav {

namespace {

/// Buckets of the exported series: every step of runs up to this long is drawn as it is.
constexpr std::size_t kExportBuckets = 4096;

/// The charts keep headroom on their step axis so that a live view rescales rarely; a figure
/// of a finished run shows exactly steps 0 to the end, with about eight ticks.
void fitStepAxis(QChart* chart, double steps) {
    for (QAbstractAxis* axis : chart->axes(Qt::Horizontal))
        if (auto* value = qobject_cast<QValueAxis*>(axis)) {
            value->setRange(0, std::max(1.0, steps));
            value->setTickType(QValueAxis::TicksDynamic);
            value->setTickAnchor(0);
            value->setTickInterval(niceStep(std::max(1.0, steps) / 8.0));
        }
}

/// A vertical dashed line at step `x` across the chart's y range, with a legend entry.
void addStepMarker(QChart* chart, double x, const QString& name, const QColor& color) {
    const auto xAxes = chart->axes(Qt::Horizontal);
    const auto yAxes = chart->axes(Qt::Vertical);
    if (xAxes.isEmpty() || yAxes.isEmpty())
        return;
    double lo = 0, hi = 1;
    if (auto* y = qobject_cast<QValueAxis*>(yAxes.front())) {  // QCategoryAxis is one too
        lo = y->min();
        hi = y->max();
    }
    auto* line = new QLineSeries;
    line->setName(name);
    *line << QPointF(x, lo) << QPointF(x, hi);
    line->setPen(QPen(color, 1.6, Qt::DashLine));
    chart->addSeries(line);
    line->attachAxis(xAxes.front());
    line->attachAxis(yAxes.front());
}

std::filesystem::path pathOf(const QString& dir, const QString& name) {
    return std::filesystem::path(QFile::encodeName(QDir(dir).filePath(name)).toStdString());
}

}  // namespace

bool writePaperFigures(const Simulation& simulation, const QString& dir,
                       const PaperFigureOptions& options, QString* error, QStringList* written) {
    if (!QDir().mkpath(dir)) {
        if (error)
            *error = QObject::tr("%1: cannot create the directory").arg(dir);
        return false;
    }
    if (!isTabular(simulation.agent().learner())) {
        if (error)
            *error = QObject::tr(
                         "The paper's Figs. 10 and 11 follow a Q-table of states; this run learns "
                         "with %1, which has none. Choose a tabular update rule in Parameters and "
                         "Reset learning to export them.")
                         .arg(QString::fromUtf8(learnerName(simulation.agent().learner()).data()));
        return false;
    }
    const History& history = simulation.history();
    const StateEncoder& encoder = simulation.encoder();
    const PaperFindings findings = analysePaperRun(simulation, options.report);
    // The window's charts for Figs. 9 to 11.
    ActionHistoryChart actions;
    AllActionValuesChart allValues;
    ChosenStatesChart chosenStates;
    std::vector<int> chosen;
    for (int state :
         options.chosenStates.empty() ? chosenStates.chosenStates() : options.chosenStates)
        if (state >= 0 && state < encoder.stateCount())
            chosen.push_back(state);
    chosenStates.setChosenStates(chosen);
    PaperReportOptions report = options.report;
    report.fig11States.clear();
    for (int state : chosen)
        report.fig11States.push_back(encoder.label(state));

    // The CSV files and the report first: they are what the figures are checked against.
    try {
        AtomicFileSet files;
        files.stage(pathOf(dir, QString(kFig8TrajectoryName) + ".csv"),
                    trajectoryCsv(history, findings.trajectoryEpisode));
        files.stage(pathOf(dir, QString(kFig9ActionsName) + ".csv"), actionsCsv(history));
        files.stage(pathOf(dir, QString(kFig10QHistoryName) + ".csv"),
                    qHistoryCsv(history, encoder, options.report.settle.windowSteps));
        files.stage(pathOf(dir, QString(kFig11QStatesName) + ".csv"),
                    qStatesCsv(history, encoder, chosen));
        files.stage(pathOf(dir, kPaperReportName),
                    paperReportMarkdown(simulation, findings, report));
        files.commit();
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
    if (written) {
        for (const char* name :
             {kFig8TrajectoryName, kFig9ActionsName, kFig10QHistoryName, kFig11QStatesName})
            written->append(QString(name) + ".csv");
        written->append(kPaperReportName);
    }

    HistorySeries series(kExportBuckets);
    const ValueRows rows(encoder);
    series.consume(history, rows.count());
    const std::array<HistoryChart*, 3> charts{&actions, &allValues, &chosenStates};
    for (HistoryChart* chart : charts)
        chart->setPresentationScale(1.25);  // print-sized titles, labels and lines
    allValues.setLegendVisible(true);
    for (HistoryChart* chart : charts)
        chart->update(series, rows);
    const double steps = static_cast<double>(history.size());
    for (HistoryChart* chart : charts)
        fitStepAxis(chart->chart(), steps);
    // Name the chosen states in Fig. 11's title, as the paper's caption does.
    QStringList chosenLabels;
    for (int state : chosen)
        chosenLabels << QString::fromStdString(stateVectorText(encoder.label(state)));
    chosenStates.chart()->setTitle(QObject::tr("Q-values of states %1 (paper Fig. 11)")
                                       .arg(chosenLabels.join(QObject::tr(" and "))));
    const std::size_t split = options.report.backwardSplitStep;
    if (steps > static_cast<double>(split)) {
        QChart* actionsChart = actions.chart();
        addStepMarker(actionsChart, static_cast<double>(split),
                      QObject::tr("step %1 (the paper: backward moves rare after it)").arg(split),
                      QColor(200, 40, 40));
        actionsChart->legend()->setAlignment(Qt::AlignBottom);
        actionsChart->legend()->show();
    }
    for (QChart* chart : {allValues.chart(), chosenStates.chart()}) {
        if (findings.greedySettleStep > 0)
            addStepMarker(chart, static_cast<double>(findings.greedySettleStep),
                          QObject::tr("greedy policy settled"), QColor(90, 90, 90));
        if (findings.qSettleStep && *findings.qSettleStep > 0)
            addStepMarker(chart, static_cast<double>(*findings.qSettleStep),
                          QObject::tr("Q-values settled"), QColor(200, 40, 40));
    }
    const std::pair<HistoryChart*, const char*> figures[] = {
        {&actions, kFig9ActionsName},
        {&allValues, kFig10QHistoryName},
        {&chosenStates, kFig11QStatesName},
    };
    for (const auto& [figure, name] : figures) {
        QChart* chart = figure->chart();
        for (const char* suffix : {".png", ".svg"}) {
            const QString file = QString(name) + suffix;
            if (!saveChartFigure(chart, options.chartSize, QDir(dir).filePath(file), error))
                return false;
            if (written)
                written->append(file);
        }
    }
    for (const char* suffix : {".png", ".svg"}) {
        const QString file = QString(kFig8TrajectoryName) + suffix;
        if (!saveTrajectoryFigure(simulation.maze(), history, findings.trajectoryEpisode,
                                  options.trajectorySize, QDir(dir).filePath(file), error))
            return false;
        if (written)
            written->append(file);
    }
    return true;
}

}  // namespace qnav
