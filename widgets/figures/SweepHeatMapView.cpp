#include "widgets/figures/SweepHeatMapView.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace qnav {

SweepHeatMapView::SweepHeatMapView(QWidget* parent) : QWidget(parent) {
    setObjectName("sweepHeatMap");
    setMinimumSize(320, 200);
    setCursor(Qt::PointingHandCursor);
    setToolTip(tr("Click a cell to watch a typical run of it in the main window"));
}

void SweepHeatMapView::setData(const SweepHeatMapData& data) {
    data_ = data;
    update();
}

void SweepHeatMapView::setMeasure(SweepMeasure measure) {
    measure_ = measure;
    update();
}

QSize SweepHeatMapView::sizeHint() const {
    return data_.axes.empty() ? QSize(520, 360) : sweepHeatMapSize(data_);
}

QTransform SweepHeatMapView::toWidget() const {
    const QSize natural = sweepHeatMapSize(data_);
    const double scale = std::min(width() / static_cast<double>(natural.width()),
                                  height() / static_cast<double>(natural.height()));
    QTransform transform;
    transform.translate((width() - natural.width() * scale) / 2.0,
                        (height() - natural.height() * scale) / 2.0);
    transform.scale(scale, scale);
    return transform;
}

std::optional<std::size_t> SweepHeatMapView::cellAt(const QPointF& point) const {
    if (data_.axes.empty())
        return std::nullopt;
    bool invertible = false;
    const QTransform back = toWidget().inverted(&invertible);
    if (!invertible)
        return std::nullopt;
    return sweepCellAt(sweepHeatMapSize(data_), data_, back.map(point));
}

std::optional<QPointF> SweepHeatMapView::centreOf(std::size_t cell) const {
    // Found by looking, so that it agrees with cellAt whatever the layout.
    for (int y = 0; y < height(); y += 2)
        for (int x = 0; x < width(); x += 2) {
            if (cellAt(QPointF(x, y)) != cell)
                continue;
            int right = x;
            while (cellAt(QPointF(right + 1, y)) == cell)
                ++right;
            int bottom = y;
            while (cellAt(QPointF(x, bottom + 1)) == cell)
                ++bottom;
            return QPointF((x + right) / 2.0, (y + bottom) / 2.0);
        }
    return std::nullopt;
}

void SweepHeatMapView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().window());
    if (data_.axes.empty())
        return;
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setTransform(toWidget());
    paintSweepHeatMap(painter, sweepHeatMapSize(data_), data_, measure_);
}

void SweepHeatMapView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        if (const auto cell = cellAt(event->position()))
            emit cellClicked(*cell);
}

}  // namespace qnav
