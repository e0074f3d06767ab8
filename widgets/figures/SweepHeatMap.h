#pragma once
// The heat maps of a parameter sweep (`qnav-cli sweep`, the GUI's sweep dialog): one cell per
// grid cell, coloured by the escape rate or the median steps to exit, with its number written in,
// the colour scale, the axes named after the parameters with their units, and the cell of the
// default parameters outlined. One key: a single row; two: the first across, the second up;
// three: one panel per value of the third. The same painting serves the files and the live
// dialog, where cells without results yet are grey.

#include "core/experiments/SweepResults.h"

#include <QRectF>
#include <QSize>
#include <QString>

#include <optional>
#include <vector>

class QPainter;

namespace qnav {

enum class SweepMeasure { EscapeRate, MedianSteps };

/// What a heat map shows: the grid and, per cell, its summary once it has one.
struct SweepHeatMapData {
    std::vector<SweepAxis> axes;
    std::vector<std::optional<SweepCellSummary>> cells;  ///< by cell index
    std::size_t seedCount = 0;
    int maxSteps = 0;  ///< the step limit (a run that did not get out counts as this)
};

/// Every cell summarised (a finished sweep).
SweepHeatMapData heatMapData(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells);

/// The canvas size the heat map is drawn at (logical pixels).
QSize sweepHeatMapSize(const SweepHeatMapData& data);
/// Paints the heat map of `measure` on a `size` canvas.
void paintSweepHeatMap(QPainter& painter, const QSize& size, const SweepHeatMapData& data,
                       SweepMeasure measure);
/// The cell drawn at `point` of a heat map painted on a `size` canvas, if any.
std::optional<std::size_t> sweepCellAt(const QSize& size, const SweepHeatMapData& data,
                                       const QPointF& point);
/// Saves the heat map as PNG or SVG (by suffix). False and `error` on failure.
bool saveSweepHeatMap(const SweepHeatMapData& data, SweepMeasure measure, const QString& path,
                      QString* error);
/// File base names: "heatmap_escape_rate", "heatmap_median_steps".
QString sweepHeatMapName(SweepMeasure measure);
/// Every heat map of a finished sweep's folder (escape rate and median steps, PNG and SVG) into
/// `dir`, for `qnav-cli sweep`/`merge` and the GUI's export alike. False and `error` on failure.
bool saveSweepHeatMaps(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells,
                       const QString& dir, QString* error);
/// Their names for a message: "heatmap_escape_rate.png/.svg, heatmap_median_steps.png/.svg".
QString sweepHeatMapFilesText();

}  // namespace qnav
