#include "widgets/scene/PlaceMapItem.h"

#include "widgets/scene/SceneDrawing.h"

#include <QGraphicsSceneHoverEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace qnav {

PlaceMapItem::PlaceMapItem() {
    setZValue(0.5);  // over the floor and the exit, under the walls, the trail and the robot
    setAcceptHoverEvents(true);
    setVisible(false);
}

QColor PlaceMapItem::actionColour(int action) {
    // The sonar cones' colours of the side each action turns to (RobotItem): left blue, right
    // orange, ahead green.
    static const QColor colours[] = {QColor(40, 110, 220), QColor(225, 120, 20),
                                     QColor(30, 160, 70)};
    return colours[std::clamp(action, 0, 2)];
}

QColor PlaceMapItem::stateColour(int state, int stateCount) {
    // Hues a golden angle apart: neighbouring state numbers never look alike, for any count.
    const double hue = std::fmod(state * 137.508, 360.0);
    const int lightness = stateCount > 12 ? 120 + 40 * (state % 3) : 150;
    return QColor::fromHsl(static_cast<int>(hue), 170, lightness);
}

void PlaceMapItem::setMap(PlaceMap map, Colouring colouring, int stateCount, Describe describe) {
    prepareGeometryChange();
    map_ = std::move(map);
    colouring_ = colouring;
    stateCount_ = std::max(stateCount, 1);
    describe_ = std::move(describe);
    double low = 0.0, high = 0.0;
    QRectF bounds;
    const double half = map_.cellM / 2;
    for (std::size_t i = 0; i < map_.places.size(); ++i) {
        const PlaceSample& p = map_.places[i];
        const double v = p.q[static_cast<std::size_t>(p.greedyAction)];
        low = i == 0 ? v : std::min(low, v);
        high = i == 0 ? v : std::max(high, v);
        bounds |= QRectF(p.centreM.x() - half, p.centreM.y() - half, map_.cellM, map_.cellM);
    }
    bounds_ = bounds;
    valueLow_ = low;
    valueSpan_ = high - low;
    update();
}

void PlaceMapItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    const double half = map_.cellM / 2;
    painter->setPen(Qt::NoPen);
    for (const PlaceSample& p : map_.places) {
        QColor colour;
        if (colouring_ == Colouring::States) {
            colour = stateColour(p.state, stateCount_);
        } else {
            // The greedy action in its sonar side's colour (L blue, R orange, F green), darker
            // where its value is higher (from the map's lowest greedy value to its highest).
            const double v = p.q[static_cast<std::size_t>(p.greedyAction)];
            const double t = valueSpan_ > 0 ? (v - valueLow_) / valueSpan_ : 1.0;
            colour = actionColour(p.greedyAction);
            colour = QColor::fromHslF(colour.hslHueF(), colour.hslSaturationF(),
                                      static_cast<float>(0.85 - 0.4 * t));
        }
        colour.setAlpha(150);
        painter->setBrush(colour);
        painter->drawRect(
            QRectF(p.centreM.x() - half, p.centreM.y() - half, map_.cellM, map_.cellM));
    }
    if (colouring_ != Colouring::Values)
        return;
    // The greedy action as an arrow from the square's centre: ahead along the map's heading for
    // F, turned a quarter to the left or right for L and R (the turn's side, not its angle).
    painter->setPen(cosmeticPen(QColor(40, 40, 40), 1.2));
    const double length = map_.cellM * 0.8;
    for (const PlaceSample& p : map_.places) {
        // One arrow for every other place each way: a field to read, not a carpet.
        if (std::lround(p.centreM.x() / map_.cellM) % 2 != 0 ||
            std::lround(p.centreM.y() / map_.cellM) % 2 != 0)
            continue;
        const double turn = p.greedyAction == 0 ? M_PI / 2 : p.greedyAction == 1 ? -M_PI / 2 : 0.0;
        const double angle = map_.headingRad + turn;
        const QPointF from = toQt(p.centreM);
        const QPointF to = from + QPointF(std::cos(angle), std::sin(angle)) * length;
        painter->drawLine(from, to);
        const QPointF back = QPointF(std::cos(angle), std::sin(angle)) * (length * 0.45);
        const QPointF side = QPointF(-std::sin(angle), std::cos(angle)) * (length * 0.3);
        painter->drawLine(to, to - back + side);
        painter->drawLine(to, to - back - side);
    }
}

const PlaceSample* PlaceMapItem::placeAt(const QPointF& pointM) const {
    const double half = map_.cellM / 2;
    for (const PlaceSample& p : map_.places)
        if (std::abs(p.centreM.x() - pointM.x()) <= half &&
            std::abs(p.centreM.y() - pointM.y()) <= half)
            return &p;
    return nullptr;
}

void PlaceMapItem::hoverMoveEvent(QGraphicsSceneHoverEvent* event) {
    const PlaceSample* place = placeAt(event->pos());
    setToolTip(place && describe_ ? describe_(*place) : QString());
    QGraphicsItem::hoverMoveEvent(event);
}

}  // namespace qnav
