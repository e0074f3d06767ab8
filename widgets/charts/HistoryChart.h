#pragma once
// One of the paper's figures as a Qt Chart fed from HistorySeries; one subclass per figure
// (AllActionValuesChart, ChosenStatesChart, ActionHistoryChart, LearningCurveChart,
// TauRewardChart). The same objects draw in the GUI and headless (figure export). The lines over
// steps are drawn by PlotLineLayers (owned by the chart); each line's QLineSeries holds no points,
// only its name, pen and visibility (the legend, the toggles).

#include "widgets/charts/StepAxis.h"

#include <QChart>
#include <QFont>
#include <QLineF>
#include <QList>
#include <QObject>
#include <QPointF>
#include <QPointer>

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

class QAbstractAxis;
class QGraphicsLineItem;
class QAbstractSeries;
class QValueAxis;

namespace qnav {

class HistorySeries;
class MinMaxDownsampler;
class PlotLineLayer;
class ValueRows;

class HistoryChart : public QObject {
    Q_OBJECT
  public:
    ~HistoryChart() override;

    /// The chart. A QChartView that shows it owns it (and may delete it first: then null);
    /// until one does, this object owns it.
    QChart* chart() const { return chart_; }
    /// Re-reads `series` into the chart: at most two points per bucket per line, and only the
    /// lines whose source changed. `rows` names the states of the Q-value figures.
    virtual void update(const HistorySeries& series, const ValueRows& rows) = 0;
    /// Fonts (and for the Q-value figures, lines) `scale` times the GUI's, for presentation mode
    /// and printed figures; 1 gives the chart's own fonts and lines back exactly.
    virtual void setPresentationScale(double scale);
    /// How often the figure's lines were redrawn from scratch on screen (benchmark, tests).
    virtual int fullRedrawCount() const { return 0; }

    /// A vertical cursor line at the replayed step `stepNumber` (1-based) of episode `episode`
    /// (the timeline's), or none; it follows resizes and axis changes.
    void setCursor(std::optional<std::pair<double, int>> stepAndEpisode);
    /// Where the cursor is drawn on the horizontal axis: the step number; the learning curve,
    /// whose axis counts episodes, the episode.
    virtual double cursorX(double stepNumber, int episode) const;
    /// The cursor's line in chart coordinates, or none when there is no cursor or it lies
    /// outside the axis' range (for tests).
    std::optional<QLineF> cursorLine() const;
    /// Puts the cursor where its step now is (after the axes changed).
    void placeCursor();

    /// Lets a click on a legend entry hide or show its series (the entry stays, greyed).
    static void makeLegendToggleable(QChart* chart);

  protected:
    /// A chart titled `title`, legend on the right, no animation.
    HistoryChart(const QString& title, QObject* parent);

    /// The last setPresentationScale(), 1 before any.
    double presentationScale() const { return scale_; }
    /// The chart's `which`th value axis of `orientation`, or null.
    QValueAxis* valueAxis(Qt::Orientation orientation, int which = 0) const;
    /// The chart's horizontal axis over the steps `series` holds.
    StepAxis stepAxis(const HistorySeries& series) const;

    /// A value axis titled `title` with plain number labels, for the caller to add to the chart.
    static QValueAxis* makeValueAxis(const QString& title);
    /// Adds a step axis below and a `yTitle` value axis on the left, and a line layer drawing
    /// against them (owned by the chart).
    PlotLineLayer* addStepLineAxes(const QString& yTitle);
    /// Adds `series` to `chart` (which takes it) against its axes `x` and `y`.
    static void attach(QChart* chart, QAbstractSeries* series, QAbstractAxis* x, QAbstractAxis* y);

    /// A line's points from its downsampler, and how many of them are final.
    using PointsOf =
        std::function<QList<QPointF>(const MinMaxDownsampler&, double xOffset, qsizetype* stable)>;
    /// The downsampler's points as they are.
    static QList<QPointF> plainPoints(const MinMaxDownsampler& data, double xOffset,
                                      qsizetype* stable);
    /// The sources of the lines Q(state, action) of `cells` in `series`, widening [lo, hi] to
    /// their values; all null while the series holds no steps for `stateCount` states.
    static std::vector<const MinMaxDownsampler*> actionValueSources(
        const HistorySeries& series, const std::vector<std::pair<int, int>>& cells, int stateCount,
        double& lo, double& hi);
    /// Fits the axes, then hands every line whose source changed since it was last drawn
    /// (`drawn` holds the source revisions drawn, 0 for never) its new points and how many are
    /// final. Axis changes cost nothing here: the layer redraws itself once at the new scale.
    static void refill(PlotLineLayer& layer, const std::vector<const MinMaxDownsampler*>& sources,
                       std::vector<std::uint64_t>& drawn, const PointsOf& pointsOf,
                       const StepAxis& x, QValueAxis* y, double yLo, double yHi);

  private:
    /// The fonts the chart had before a presentation scale first changed them.
    struct Fonts {
        QFont title, legend;
        std::vector<std::pair<QFont, QFont>> axes;  ///< labels and title, in axes() order
    };

    QPointer<QChart> chart_;
    QGraphicsLineItem* cursorItem_ = nullptr;  ///< a child of the chart
    std::optional<double> cursorX_;
    double scale_ = 1.0;
    std::optional<Fonts> ownFonts_;
};

}  // namespace qnav
