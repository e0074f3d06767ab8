#include "widgets/editor/EditorOverlayItem.h"

#include "widgets/editor/MazeDocument.h"
#include "widgets/scene/SceneDrawing.h"

#include <QGraphicsScene>
#include <QPainter>

namespace qnav {

EditorOverlayItem::EditorOverlayItem(const MazeDocument* document) : document_(document) {
    setZValue(50);  // above the maze and the robot
    setAcceptedMouseButtons(Qt::NoButton);
}

void EditorOverlayItem::setPreviewPolyline(const QPolygonF& pointsM) {
    previewPolyline_ = pointsM;
    update();
}

void EditorOverlayItem::setPreviewRect(const QRectF& rectM, bool rubberBand) {
    previewRect_ = rectM;
    rubberBand_ = rubberBand;
    update();
}

void EditorOverlayItem::clearPreview() {
    previewPolyline_.clear();
    previewRect_ = QRectF();
    update();
}

QRectF EditorOverlayItem::boundingRect() const {
    // The whole scene: highlights and previews can be anywhere, and there is one such item.
    return scene() ? scene()->sceneRect().adjusted(-100, -100, 100, 100) : QRectF();
}

void EditorOverlayItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const Maze& maze = document_->maze();
    const QColor highlight(30, 120, 255);
    const QColor halo(30, 120, 255, 70);
    painter->setBrush(Qt::NoBrush);
    for (const auto& item : document_->selection()) {
        if (!item.existsIn(maze))
            continue;
        const auto i = static_cast<std::size_t>(item.index);
        switch (item.kind) {
            case MazeItemRef::Kind::Wall: {
                const QLineF line(toQt(maze.walls[i].fromM), toQt(maze.walls[i].toM));
                painter->setPen(cosmeticPen(halo, 12));
                painter->drawLine(line);
                painter->setPen(cosmeticPen(highlight, 2));
                painter->drawLine(line);
                painter->setPen(cosmeticPen(highlight, 7));
                painter->drawPoints(QPolygonF{line.p1(), line.p2()});
                break;
            }
            case MazeItemRef::Kind::Box: {
                QPolygonF polygon;
                for (const auto& c : maze.boxes[i].corners())
                    polygon << toQt(c);
                painter->setPen(cosmeticPen(halo, 10));
                painter->drawPolygon(polygon);
                painter->setPen(cosmeticPen(highlight, 2));
                painter->drawPolygon(polygon);
                break;
            }
            case MazeItemRef::Kind::Cone: {
                const double r = maze.cones[i].radiusM;
                painter->setPen(cosmeticPen(highlight, 2));
                painter->drawEllipse(toQt(maze.cones[i].centerM), r * 1.3, r * 1.3);
                break;
            }
            case MazeItemRef::Kind::Start: {
                const QPointF p = toQt(maze.start.positionM);
                painter->setPen(cosmeticPen(highlight, 2));
                painter->drawEllipse(p, 0.25, 0.25);
                const double a = degToRad(maze.start.headingDeg);
                painter->drawLine(p, p + QPointF(std::cos(a), std::sin(a)) * 0.4);
                break;
            }
            case MazeItemRef::Kind::Exit:
                painter->setPen(cosmeticPen(highlight, 2, Qt::DashLine));
                painter->drawRect(QRectF(toQt(maze.exit.minM), toQt(maze.exit.maxM)).normalized());
                break;
        }
    }
    const QColor preview(200, 30, 120);
    if (previewPolyline_.size() >= 2) {
        // The segments already placed solid; the one that follows the cursor dashed, since it is
        // no wall yet.
        const qsizetype placed = previewPolyline_.size() - 1;
        painter->setPen(cosmeticPen(preview, 3));
        if (placed >= 2)
            painter->drawPolyline(previewPolyline_.first(placed));
        painter->setPen(cosmeticPen(preview, 2.5, Qt::DashLine));
        painter->drawLine(previewPolyline_[placed - 1], previewPolyline_[placed]);
    }
    if (!previewPolyline_.isEmpty()) {
        painter->setPen(cosmeticPen(preview, 7));
        painter->drawPoints(previewPolyline_);
    }
    if (!previewRect_.isNull()) {
        painter->setPen(cosmeticPen(rubberBand_ ? highlight : preview, 1.5, Qt::DashLine));
        painter->setBrush(rubberBand_ ? QColor(30, 120, 255, 30) : QColor(200, 30, 120, 30));
        painter->drawRect(previewRect_.normalized());
    }
}

}  // namespace qnav
