#include "widgets/scene/MazeView.h"

#include "widgets/scene/MazeScene.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace qnav {

MazeView::MazeView(MazeScene* scene, QWidget* parent)
    : QGraphicsView(scene, parent), mazeScene_(scene) {
    setRenderHint(QPainter::Antialiasing);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setBackgroundBrush(QColor(250, 250, 246));
    setMouseTracking(true);
    // A maze file dropped on the view goes to the main window, which opens it: nothing in the
    // scene takes drops, and a view that accepted them would swallow the drag.
    setAcceptDrops(false);
    viewport()->setAcceptDrops(false);
    scale(100, -100);  // 100 px per metre, y up
}

void MazeView::setShowGrid(bool on) {
    showGrid_ = on;
    viewport()->update();
}

void MazeView::fitToMaze() {
    fitInView(mazeScene_->mazeRect(), Qt::KeepAspectRatio);
    userZoomed_ = false;
}

void MazeView::zoomIn() {
    zoomBy(1.25);
}
void MazeView::zoomOut() {
    zoomBy(0.8);
}

void MazeView::zoomBy(double factor) {
    const double current = transform().m11();
    if ((current > 2000 && factor > 1) || (current < 5 && factor < 1))
        return;
    scale(factor, factor);
    userZoomed_ = true;
}

void MazeView::wheelEvent(QWheelEvent* event) {
    zoomBy(std::pow(1.0015, event->angleDelta().y()));
    event->accept();
}

void MazeView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::MiddleButton || middlePanFrom_) {
        QGraphicsView::mousePressEvent(event);
        return;
    }
    middlePanFrom_ = event->position().toPoint();
    cursorBeforePan_ = viewport()->cursor();
    viewport()->setCursor(Qt::ClosedHandCursor);
    event->accept();
}

void MazeView::mouseMoveEvent(QMouseEvent* event) {
    if (middlePanFrom_ && event->buttons().testFlag(Qt::MiddleButton)) {
        // The scene follows the cursor, as with the hand drag outside edit mode.
        const QPoint now = event->position().toPoint();
        const QPoint delta = now - *middlePanFrom_;
        middlePanFrom_ = now;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        event->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(event);
}

void MazeView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::MiddleButton || !middlePanFrom_) {
        QGraphicsView::mouseReleaseEvent(event);
        return;
    }
    middlePanFrom_.reset();
    viewport()->setCursor(cursorBeforePan_);
    event->accept();
}

void MazeView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    if (!userZoomed_)
        fitToMaze();
}

void MazeView::paintEvent(QPaintEvent* event) {
    QElapsedTimer timer;
    timer.start();
    // The Q-row card on the side of the robot where it fits in this view (zoom, pan, resize and
    // the robot's moves all come through here).
    if (auto* maze = qobject_cast<MazeScene*>(scene()))
        maze->fitActionValueCardIn(*this);
    QGraphicsView::paintEvent(event);
    emit repainted(static_cast<double>(timer.nsecsElapsed()) / 1e6);
}

void MazeView::drawBackground(QPainter* painter, const QRectF& rect) {
    QGraphicsView::drawBackground(painter, rect);
    if (!showGrid_)
        return;
    const double step = 0.5;
    QPen minor(QColor(225, 225, 218));
    minor.setCosmetic(true);
    QPen major(QColor(200, 200, 192));
    major.setCosmetic(true);
    const double left = std::floor(rect.left() / step) * step;
    const double bottom = std::floor(rect.top() / step) * step;
    for (double x = left; x <= rect.right(); x += step) {
        painter->setPen(std::fmod(std::abs(x) + 1e-9, 1.0) < 1e-6 ? major : minor);
        painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
    }
    for (double y = bottom; y <= rect.bottom(); y += step) {
        painter->setPen(std::fmod(std::abs(y) + 1e-9, 1.0) < 1e-6 ? major : minor);
        painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    }
}

}  // namespace qnav
