#pragma once
// Saving what a widget shows as PNG (pixels) or SVG (vectors), chosen by the file's suffix. The
// write goes through a temporary file (QSaveFile), so a failed export never leaves half a file.

#include <QSize>
#include <QString>

class QWidget;
class QChart;

namespace qnav {

/// Saves `widget` as drawn now. Returns false and sets `error` on failure.
bool saveWidgetFigure(QWidget* widget, const QString& path, QString* error);
/// Renders `chart` at `size` through an offscreen QChartView (works with no display).
bool saveChartFigure(QChart* chart, const QSize& size, const QString& path, QString* error);

}  // namespace qnav
