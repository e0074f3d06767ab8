#include "widgets/figures/SweepHeatMap.h"

#include "core/common/NumberFormat.h"
#include "core/config/ParamRegistry.h"
#include "widgets/figures/FigureExport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>

namespace qnav {

namespace {

constexpr double kCellPx = 64.0;        ///< side of one cell
constexpr double kMarginLeft = 110.0;   ///< room for the y axis's name and values
constexpr double kHeaderPx = 56.0;      ///< the figure's title and note, at the top
constexpr double kMarginTop = 34.0;     ///< a panel's title (the third key's value)
constexpr double kMarginBottom = 64.0;  ///< the x axis's name and values
constexpr double kPanelGap = 36.0;
constexpr double kScaleWidth = 150.0;  ///< the colour scale at the right
constexpr std::size_t kPanelsPerRow = 3;

/// The panel layout: columns (first key), rows (second key), panels (third key).
struct Layout {
    std::size_t columns = 1, rows = 1, panels = 1, panelColumns = 1, panelRows = 1;
    double panelWidth = 0, panelHeight = 0;
};

Layout layoutOf(const SweepHeatMapData& data) {
    Layout l;
    if (!data.axes.empty())
        l.columns = data.axes[0].values.size();
    if (data.axes.size() > 1)
        l.rows = data.axes[1].values.size();
    if (data.axes.size() > 2)
        l.panels = data.axes[2].values.size();
    l.panelColumns = std::min(l.panels, kPanelsPerRow);
    l.panelRows = (l.panels + kPanelsPerRow - 1) / kPanelsPerRow;
    l.panelWidth = kMarginLeft + static_cast<double>(l.columns) * kCellPx;
    l.panelHeight = kMarginTop + static_cast<double>(l.rows) * kCellPx + kMarginBottom;
    return l;
}

/// The rectangle of the cell (column, row) in panel `panel`; row 0 at the bottom.
QRectF cellRect(const Layout& l, std::size_t panel, std::size_t column, std::size_t row) {
    const double panelX = static_cast<double>(panel % kPanelsPerRow) * (l.panelWidth + kPanelGap);
    const double panelY = kHeaderPx + static_cast<double>(panel / kPanelsPerRow) * l.panelHeight;
    const double x = panelX + kMarginLeft + static_cast<double>(column) * kCellPx;
    const double y = panelY + kMarginTop + static_cast<double>(l.rows - 1 - row) * kCellPx;
    return {x, y, kCellPx, kCellPx};
}

/// The cell index of (column, row, panel): the grid numbers cells with the first key slowest.
std::size_t cellIndex(const Layout& l, std::size_t column, std::size_t row, std::size_t panel) {
    return (column * l.rows + row) * l.panels + panel;
}

/// Viridis, the perceptually even colour map (dark blue, green, yellow), from five of its
/// colours: the scale reads the same to colour-blind students and in black and white.
QColor viridis(double t) {
    static constexpr std::array<std::array<double, 3>, 5> stops{
        {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
    t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const auto i = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
    const double f = t - static_cast<double>(i);
    auto mix = [&](int c) {
        return static_cast<int>(std::lround(stops[i][static_cast<std::size_t>(c)] * (1 - f) +
                                            stops[i + 1][static_cast<std::size_t>(c)] * f));
    };
    return {mix(0), mix(1), mix(2)};
}

/// The measure of a cell, and where it lies on the scale (0 worst, 1 best).
double measureOf(const SweepCellSummary& c, SweepMeasure measure) {
    return measure == SweepMeasure::EscapeRate ? c.escape.estimate : c.steps.median;
}

double scaleOf(double value, SweepMeasure measure, int maxSteps) {
    if (measure == SweepMeasure::EscapeRate)
        return value;
    return maxSteps > 0 ? 1.0 - value / maxSteps : 0.0;  // fewer steps is better
}

QString valueText(double value, SweepMeasure measure) {
    if (measure == SweepMeasure::EscapeRate)
        return QString::number(std::lround(100.0 * value)) + "%";
    return QString::fromStdString(formatNumber(std::round(value)));
}

QString axisName(const SweepAxis& axis) {
    const ParamSpec* spec = findParameter(axis.key);
    QString name = QString::fromStdString(axis.key);
    if (spec && !spec->unit.empty())
        name += " (" + QString::fromStdString(spec->unit) + ")";
    return name;
}

QString title(const SweepHeatMapData& data, SweepMeasure measure) {
    const QString what = measure == SweepMeasure::EscapeRate
                             ? QCoreApplication::translate("SweepHeatMap", "Escape rate")
                             : QCoreApplication::translate("SweepHeatMap", "Median steps to exit");
    return QCoreApplication::translate("SweepHeatMap", "%1, episode 1, %2 seeds per cell")
        .arg(what)
        .arg(data.seedCount);
}

/// The line under the title: how the numbers are counted.
QString note(const SweepHeatMapData& data, SweepMeasure measure) {
    if (measure == SweepMeasure::EscapeRate)
        return QCoreApplication::translate("SweepHeatMap",
                                           "the share of seeds whose robot got out");
    return QCoreApplication::translate("SweepHeatMap",
                                       "a run that did not get out counts as its step limit, %1")
        .arg(data.maxSteps);
}

}  // namespace

SweepHeatMapData heatMapData(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells) {
    SweepHeatMapData data;
    data.axes = spec.grid.axes();
    data.cells.assign(cells.begin(), cells.end());
    data.seedCount = spec.seedCount();
    data.maxSteps = spec.params.maxSteps;
    return data;
}

QSize sweepHeatMapSize(const SweepHeatMapData& data) {
    const Layout l = layoutOf(data);
    const double width =
        static_cast<double>(l.panelColumns) * (l.panelWidth + kPanelGap) - kPanelGap + kScaleWidth;
    const double height = kHeaderPx + static_cast<double>(l.panelRows) * l.panelHeight + 8.0;
    return {static_cast<int>(std::ceil(std::max(width, 520.0))),
            static_cast<int>(std::ceil(height))};
}

void paintSweepHeatMap(QPainter& painter, const QSize& size, const SweepHeatMapData& data,
                       SweepMeasure measure) {
    const Layout l = layoutOf(data);
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing, true);
    QFont font = painter.font();
    font.setPointSizeF(9.0);
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    // The default parameters: which value index each axis's default has (none when off grid).
    std::vector<std::optional<std::size_t>> defaultIndex;
    for (const auto& axis : data.axes) {
        const auto it = std::find(axis.values.begin(), axis.values.end(), defaultValueOf(axis.key));
        defaultIndex.push_back(it == axis.values.end()
                                   ? std::nullopt
                                   : std::optional<std::size_t>(it - axis.values.begin()));
    }
    // The figure's title and how its numbers are counted.
    QFont titleFont = font;
    titleFont.setPointSizeF(10.5);
    titleFont.setBold(true);
    painter.setFont(titleFont);
    painter.setPen(Qt::black);
    painter.drawText(QRectF(12, 6, size.width() - 24, 24), Qt::AlignLeft | Qt::AlignVCenter,
                     title(data, measure));
    painter.setFont(font);
    bool defaultOnGrid = defaultIndex.size() == data.axes.size();
    for (const auto& index : defaultIndex)
        defaultOnGrid = defaultOnGrid && index.has_value();
    painter.drawText(QRectF(12, 30, size.width() - 24, 20), Qt::AlignLeft | Qt::AlignVCenter,
                     note(data, measure));
    for (std::size_t panel = 0; panel < l.panels; ++panel) {
        const QRectF first = cellRect(l, panel, 0, l.rows - 1);
        if (data.axes.size() > 2) {  // the panel's title: its value of the third key
            QFont panelFont = font;
            panelFont.setBold(true);
            painter.setFont(panelFont);
            painter.setPen(Qt::black);
            painter.drawText(QRectF(first.left(), first.top() - kMarginTop + 4,
                                    static_cast<double>(l.columns) * kCellPx, 22),
                             Qt::AlignCenter,
                             axisName(data.axes[2]) + " = " +
                                 QString::fromStdString(data.axes[2].values[panel]));
            painter.setFont(font);
        }
        for (std::size_t column = 0; column < l.columns; ++column)
            for (std::size_t row = 0; row < l.rows; ++row) {
                const QRectF rect = cellRect(l, panel, column, row);
                const std::size_t index = cellIndex(l, column, row, panel);
                const auto& cell = index < data.cells.size() ? data.cells[index] : std::nullopt;
                QColor fill(225, 225, 225);  // no result yet
                QString text = "...";
                if (cell) {
                    const double value = measureOf(*cell, measure);
                    const double t = scaleOf(value, measure, data.maxSteps);
                    fill = viridis(t);
                    text = valueText(value, measure);
                }
                painter.fillRect(rect, fill);
                painter.setPen(QPen(Qt::white, 1.0));
                painter.drawRect(rect);
                // Black on light colours, white on dark ones, by relative luminance.
                const double luminance =
                    0.2126 * fill.redF() + 0.7152 * fill.greenF() + 0.0722 * fill.blueF();
                painter.setPen(luminance > 0.4 ? Qt::black : Qt::white);
                painter.drawText(rect, Qt::AlignCenter, text);
                const bool isDefault =
                    defaultIndex.size() == data.axes.size() && defaultIndex[0] == column &&
                    (data.axes.size() < 2 || defaultIndex[1] == row) &&
                    (data.axes.size() < 3 || defaultIndex[2] == panel) && defaultIndex[0];
                if (isDefault) {
                    painter.setPen(QPen(QColor(220, 30, 30), 3.0));
                    painter.setBrush(Qt::NoBrush);
                    painter.drawRect(rect.adjusted(2, 2, -2, -2));
                }
            }
        // Axes: the first key's values below, the second's at the left.
        painter.setPen(Qt::black);
        const QRectF bottomRight = cellRect(l, panel, l.columns - 1, 0);
        for (std::size_t column = 0; column < l.columns; ++column) {
            const QRectF rect = cellRect(l, panel, column, 0);
            painter.drawText(QRectF(rect.left(), rect.bottom() + 2, rect.width(), 18),
                             Qt::AlignCenter, QString::fromStdString(data.axes[0].values[column]));
        }
        if (!data.axes.empty())
            painter.drawText(QRectF(first.left(), bottomRight.bottom() + 20,
                                    bottomRight.right() - first.left(), 20),
                             Qt::AlignCenter, axisName(data.axes[0]));
        if (data.axes.size() > 1) {
            for (std::size_t row = 0; row < l.rows; ++row) {
                const QRectF rect = cellRect(l, panel, 0, row);
                painter.drawText(QRectF(rect.left() - 60, rect.top(), 56, rect.height()),
                                 Qt::AlignRight | Qt::AlignVCenter,
                                 QString::fromStdString(data.axes[1].values[row]));
            }
            painter.save();
            painter.translate(first.left() - 80, (first.top() + bottomRight.bottom()) / 2);
            painter.rotate(-90);
            painter.drawText(QRectF(-150, -10, 300, 20), Qt::AlignCenter, axisName(data.axes[1]));
            painter.restore();
        }
    }
    // The colour scale.
    const double scaleX = size.width() - kScaleWidth + 30;
    const double scaleTop = kHeaderPx + kMarginTop,
                 scaleHeight = std::max(120.0, static_cast<double>(l.rows) * kCellPx);
    for (int i = 0; i < 100; ++i) {
        const double t = 1.0 - (i + 0.5) / 100.0;
        painter.fillRect(
            QRectF(scaleX, scaleTop + scaleHeight * i / 100.0, 18, scaleHeight / 100.0 + 0.5),
            viridis(t));
    }
    painter.setPen(Qt::black);
    const QString best = measure == SweepMeasure::EscapeRate ? "100%" : "0";
    const QString worst =
        measure == SweepMeasure::EscapeRate ? "0%" : QString::number(data.maxSteps);
    painter.drawText(QPointF(scaleX + 24, scaleTop + metrics.ascent()), best);
    painter.drawText(QPointF(scaleX + 24, scaleTop + scaleHeight), worst);
    painter.setPen(QPen(QColor(220, 30, 30), 3.0));
    painter.drawRect(QRectF(scaleX, scaleTop + scaleHeight + 16, 14, 14));
    painter.setPen(Qt::black);
    painter.drawText(QPointF(scaleX + 20, scaleTop + scaleHeight + 28),
                     QCoreApplication::translate("SweepHeatMap", "defaults"));
    if (!defaultOnGrid)
        painter.drawText(QPointF(scaleX, scaleTop + scaleHeight + 48),
                         QCoreApplication::translate("SweepHeatMap", "(not on this grid)"));
}

std::optional<std::size_t> sweepCellAt(const QSize&, const SweepHeatMapData& data,
                                       const QPointF& point) {
    const Layout l = layoutOf(data);
    for (std::size_t panel = 0; panel < l.panels; ++panel)
        for (std::size_t column = 0; column < l.columns; ++column)
            for (std::size_t row = 0; row < l.rows; ++row)
                if (cellRect(l, panel, column, row).contains(point))
                    return cellIndex(l, column, row, panel);
    return std::nullopt;
}

bool saveSweepHeatMap(const SweepHeatMapData& data, SweepMeasure measure, const QString& path,
                      QString* error) {
    const QSize size = sweepHeatMapSize(data);
    return savePaintedFigure(
        size, [&](QPainter& painter) { paintSweepHeatMap(painter, size, data, measure); }, path,
        error);
}

QString sweepHeatMapName(SweepMeasure measure) {
    return measure == SweepMeasure::EscapeRate ? "heatmap_escape_rate" : "heatmap_median_steps";
}

namespace {
constexpr std::array kHeatMapMeasures{SweepMeasure::EscapeRate, SweepMeasure::MedianSteps};
constexpr std::array kHeatMapSuffixes{".png", ".svg"};
}  // namespace

bool saveSweepHeatMaps(const SweepSpec& spec, const std::vector<SweepCellSummary>& cells,
                       const QString& dir, QString* error) {
    const SweepHeatMapData data = heatMapData(spec, cells);
    for (SweepMeasure measure : kHeatMapMeasures)
        for (const char* suffix : kHeatMapSuffixes)
            if (!saveSweepHeatMap(data, measure,
                                  QDir(dir).filePath(sweepHeatMapName(measure) + suffix), error))
                return false;
    return true;
}

QString sweepHeatMapFilesText() {
    QStringList names;
    for (SweepMeasure measure : kHeatMapMeasures)
        names << sweepHeatMapName(measure) + kHeatMapSuffixes[0] + "/" + kHeatMapSuffixes[1];
    return names.join(", ");
}

}  // namespace qnav
