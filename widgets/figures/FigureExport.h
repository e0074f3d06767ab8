#pragma once
// Saving what a widget shows as PNG (pixels) or SVG (vectors), chosen by the file's suffix. The
// write goes through the core's atomic writer (core/common/AtomicFileSet.h), so a failed export
// never leaves half a file.

#include <QSize>
#include <QString>

#include <functional>

class QPainter;
class QWidget;
class QChart;

namespace qnav {

/// Saves `widget` as drawn now. Returns false and sets `error` on failure.
bool saveWidgetFigure(QWidget* widget, const QString& path, QString* error);
/// Renders `chart` at `size` through an offscreen QChartView (works with no display).
bool saveChartFigure(QChart* chart, const QSize& size, const QString& path, QString* error);
/// Saves whatever `paint` draws on a `size` canvas (logical pixels; PNG at 2x on white).
bool savePaintedFigure(const QSize& size, const std::function<void(QPainter&)>& paint,
                       const QString& path, QString* error);

}  // namespace qnav
