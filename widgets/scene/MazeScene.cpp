#include "widgets/scene/MazeScene.h"

#include "core/robot/AmigoBot.h"
#include "widgets/scene/SceneDrawing.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsLineItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsRectItem>
#include <QPen>

namespace qnav {

MazeScene::MazeScene(QObject* parent) : QGraphicsScene(parent) {
    placeMap_ = new PlaceMapItem;
    addItem(placeMap_);
    trail_ = new TrailItem;
    addItem(trail_);
    robot_ = new RobotItem;
    addItem(robot_);
    greedyArrows_ = new GreedyActionArrows(robot_);  // owned by the robot, turns with it
    actionValueCard_ = new ActionValueCard;
    addItem(actionValueCard_);
    setItemIndexMethod(QGraphicsScene::NoIndex);  // the robot moves every frame
}

void MazeScene::setShowPolicy(bool on) {
    greedyArrows_->setVisible(on);
    actionValueCard_->setVisible(on);
}

bool MazeScene::showsPolicy() const {
    return actionValueCard_->isVisible();
}

void MazeScene::setPolicy(const PolicyOverlayValues& values) {
    greedyArrows_->setValues(values);
    actionValueCard_->setValues(values);
    robotMoved();
}

void MazeScene::robotMoved() {
    actionValueCard_->followRobot(robot_->snapshot().pose);
}

void MazeScene::clearMazeItems() {
    for (QGraphicsItem* item : mazeItems_) {
        removeItem(item);
        delete item;
    }
    mazeItems_.clear();
}

void MazeScene::setLineScale(double scale) {
    lineScale_ = scale;
    robot_->setLineScale(scale);
    trail_->setLineScale(scale);
    greedyArrows_->setLineScale(scale);
    setMaze(maze_);
}

void MazeScene::setMaze(const Maze& maze) {
    maze_ = maze;
    clearMazeItems();
    auto keep = [this](QGraphicsItem* item) {
        mazeItems_.push_back(item);
        return item;
    };
    const double s = lineScale_;
    // Exit region under everything.
    const QRectF exitRect(toQt(maze.exit.minM), toQt(maze.exit.maxM));
    auto* exit = new QGraphicsRectItem(exitRect.normalized());
    exit->setPen(cosmeticPen(QColor(20, 140, 60), 1.5 * s));
    exit->setBrush(QColor(60, 200, 100, 70));
    exit->setZValue(-2);
    exit->setToolTip(tr("Exit region: the episode ends when the robot's centre enters it"));
    addItem(keep(exit));

    for (const auto& wall : maze.walls) {
        auto* line = new QGraphicsLineItem(QLineF(toQt(wall.fromM), toQt(wall.toM)));
        line->setPen(cosmeticPen(QColor(40, 40, 50), 4.0 * s));
        line->setZValue(1);
        addItem(keep(line));
    }
    for (const auto& box : maze.boxes) {
        QPolygonF polygon;
        for (const auto& c : box.corners())
            polygon << toQt(c);
        auto* item = new QGraphicsPolygonItem(polygon);
        item->setPen(cosmeticPen(QColor(120, 80, 30), 1.5 * s));
        item->setBrush(QColor(205, 160, 100));
        item->setZValue(1);
        addItem(keep(item));
    }
    for (const auto& cone : maze.cones) {
        const double r = cone.radiusM;
        auto* item =
            new QGraphicsEllipseItem(cone.centerM.x() - r, cone.centerM.y() - r, 2 * r, 2 * r);
        item->setPen(cosmeticPen(QColor(200, 80, 0), 1.5 * s));
        item->setBrush(QColor(255, 140, 30));
        item->setZValue(1);
        addItem(keep(item));
    }
    // Start pose: a ghost of the robot's outline and its heading.
    QPolygonF outline;
    for (const auto& p : amigo::bodyOutline())
        outline << QPointF(p.x(), p.y());
    auto* start = new QGraphicsPolygonItem(outline);
    QPen dashed = cosmeticPen(QColor(90, 90, 90), 1.2 * s);
    dashed.setStyle(Qt::DashLine);
    start->setPen(dashed);
    start->setBrush(Qt::NoBrush);
    start->setPos(toQt(maze.start.positionM));
    start->setRotation(maze.start.headingDeg);
    start->setZValue(0);
    start->setToolTip(tr("Start pose"));
    addItem(keep(start));
    auto* arrow = new QGraphicsLineItem(QLineF(0, 0, 0.3, 0), start);
    arrow->setPen(dashed);

    Vec2 lo, hi;
    maze.bounds(lo, hi);
    if (!std::isfinite(lo.x())) {
        lo = {-2, -2};
        hi = {2, 2};
    }
    mazeRect_ = QRectF(toQt(lo), toQt(hi)).normalized().adjusted(-0.5, -0.5, 0.5, 0.5);
    // Leave room for the sonar cones beyond the walls.
    setSceneRect(mazeRect_.adjusted(-4, -4, 4, 4));
}

}  // namespace qnav
