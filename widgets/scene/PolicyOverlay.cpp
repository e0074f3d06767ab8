#include "widgets/scene/PolicyOverlay.h"

#include "core/learning/QTable.h"
#include "core/robot/AmigoBot.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/text/ValueText.h"

#include <QApplication>
#include <QFontMetricsF>
#include <QGraphicsView>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace qnav {

namespace {

const QColor kArrowColor(20, 120, 60);
/// How far ahead of the body the F arrow reaches, and the radius of the L and R arcs (metres).
constexpr double kForwardArrowM = 0.22;
constexpr double kTurnArcRadiusM = amigo::kWidthM / 2 + 0.1;
/// Where the card's corner sits from the robot's centre (metres, up and to the right): just
/// beyond the body at any heading.
constexpr double kCardOffsetM = 0.2;
constexpr double kCardPaddingPx = 5.0;

/// An arrowhead at `tip` pointing along `directionRad` (painter coordinates), `size` long.
QPainterPath arrowHead(QPointF tip, double directionRad, double size) {
    QPainterPath head;
    const double spread = 0.45;
    head.moveTo(tip);
    head.lineTo(tip -
                size * QPointF(std::cos(directionRad - spread), std::sin(directionRad - spread)));
    head.lineTo(tip -
                size * QPointF(std::cos(directionRad + spread), std::sin(directionRad + spread)));
    head.closeSubpath();
    return head;
}

}  // namespace

bool PolicyOverlayValues::isGreedy(Action action) const {
    return isGreedyAction(q, action);
}

GreedyActionArrows::GreedyActionArrows(RobotItem* robot) : QGraphicsItem(robot) {
    setZValue(1);  // above the robot's body
    setVisible(false);
}

QRectF GreedyActionArrows::boundingRect() const {
    const double r = amigo::kLengthFrontM + kForwardArrowM + 0.05;
    return {-r, -r, 2 * r, 2 * r};
}

void GreedyActionArrows::setValues(const PolicyOverlayValues& values) {
    values_ = values;
    update();
}

void GreedyActionArrows::setLineScale(double scale) {
    lineScale_ = scale;
    update();
}

void GreedyActionArrows::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    if (!values_.known)
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    QPen pen(kArrowColor, 0.03 * lineScale_, Qt::SolidLine, Qt::RoundCap);
    painter->setPen(pen);
    const double head = 0.08 * lineScale_;
    if (values_.isGreedy(Action::Forward)) {
        const QPointF from(amigo::kLengthFrontM * 0.3, 0);
        const QPointF tip(amigo::kLengthFrontM + kForwardArrowM, 0);
        painter->drawLine(from, tip - QPointF(head * 0.6, 0));
        painter->fillPath(arrowHead(tip, 0.0, head), kArrowColor);
    }
    // L turns towards +y in the robot's frame (counter-clockwise, y up), R towards -y: an arc of
    // 90 degrees around the front corner of that side, from nearly ahead to the side.
    for (const Action turn : {Action::Left, Action::Right}) {
        if (!values_.isGreedy(turn))
            continue;
        const double side = turn == Action::Left ? 1.0 : -1.0;
        const double r = kTurnArcRadiusM;
        const double startDeg = side * 15.0, sweepDeg = side * 90.0;
        QPainterPath arc;
        const QRectF circle(-r, -r, 2 * r, 2 * r);
        // QPainterPath puts angle t at (r cos t, -r sin t): in this y-up frame, angle -phi.
        arc.arcMoveTo(circle, -startDeg);
        arc.arcTo(circle, -startDeg, -sweepDeg);
        painter->setBrush(Qt::NoBrush);
        painter->drawPath(arc);
        const double endRad = degToRad(startDeg + sweepDeg);
        const QPointF tip(r * std::cos(endRad), r * std::sin(endRad));
        // Along the arc at its end: perpendicular to the radius, in the turn's sense.
        const double along = endRad + side * std::numbers::pi / 2;
        painter->fillPath(arrowHead(tip, along, head), kArrowColor);
    }
}

ActionValueCard::ActionValueCard() {
    setFlag(ItemIgnoresTransformations);
    setZValue(20);  // above the robot and its cones
    setVisible(false);
}

QStringList ActionValueCard::lines() const {
    if (!values_.known)
        return {};
    QStringList out{values_.titleIsOwn ? values_.stateLabel
                                       : tr("State %1").arg(values_.stateLabel)};
    for (const Action a : kLearnedActions) {
        const double q = values_.q[static_cast<std::size_t>(actionIndex(a))];
        out << QString("%1  %2%3")
                   .arg(QString::fromUtf8(actionLetter(a).data(),
                                          static_cast<qsizetype>(actionLetter(a).size())),
                        valueText(q), values_.isGreedy(a) ? QStringLiteral(" \u2605") : QString());
    }
    return out;
}

QSizeF ActionValueCard::textSize() const {
    QFont bold = QApplication::font();
    bold.setBold(true);
    const QFontMetricsF metrics(bold);
    double width = 0.0;
    const QStringList text = lines();
    for (const QString& line : text)
        width = std::max(width, metrics.horizontalAdvance(line));
    return {width, metrics.lineSpacing() * static_cast<double>(text.size())};
}

QRectF ActionValueCard::boundingRect() const {
    const QSizeF text = textSize();
    const double width = text.width() + 2 * kCardPaddingPx;
    const double height = text.height() + 2 * kCardPaddingPx;
    // The corner nearest the robot is the item's origin (pixels, y down).
    return {toLeft_ ? -width : 0.0, below_ ? 0.0 : -height, width, height};
}

void ActionValueCard::setValues(const PolicyOverlayValues& values) {
    prepareGeometryChange();
    values_ = values;
    update();
}

void ActionValueCard::followRobot(const Pose2& pose) {
    robotM_ = {pose.positionM.x(), pose.positionM.y()};
    place();
}

void ActionValueCard::place() {
    setPos(robotM_.x() + (toLeft_ ? -kCardOffsetM : kCardOffsetM),
           robotM_.y() + (below_ ? -kCardOffsetM : kCardOffsetM));
}

void ActionValueCard::fitIn(const QGraphicsView& view) {
    if (!isVisible() || !values_.known)
        return;
    // Where the card would be up and to the right, in the viewport's pixels.
    const QPointF corner =
        view.mapFromScene(QPointF(robotM_.x() + kCardOffsetM, robotM_.y() + kCardOffsetM));
    const QSizeF size = boundingRect().size();
    const bool toLeft = corner.x() + size.width() > view.viewport()->width();
    const bool below = corner.y() - size.height() < 0;
    if (toLeft == toLeft_ && below == below_)
        return;
    prepareGeometryChange();
    toLeft_ = toLeft;
    below_ = below;
    place();
}

void ActionValueCard::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    if (!values_.known)
        return;
    painter->setRenderHint(QPainter::Antialiasing);
    const QRectF card = boundingRect();
    painter->setPen(QPen(QColor(90, 90, 90), 1.0));
    painter->setBrush(QColor(255, 255, 255, 225));
    painter->drawRoundedRect(card, 4, 4);
    const QFont normal = QApplication::font();
    QFont bold = normal;
    bold.setBold(true);
    const double spacing = QFontMetricsF(bold).lineSpacing();
    const QStringList text = lines();
    double y = card.top() + kCardPaddingPx;
    for (qsizetype i = 0; i < text.size(); ++i) {
        // Line 0 is the state; lines 1..3 are L, R, F.
        const bool greedy =
            i > 0 && values_.isGreedy(kLearnedActions[static_cast<std::size_t>(i - 1)]);
        painter->setFont(i == 0 || greedy ? bold : normal);
        painter->setPen(greedy ? kArrowColor : QColor(30, 30, 30));
        painter->drawText(QRectF(card.left() + kCardPaddingPx, y, card.width(), spacing),
                          Qt::AlignLeft | Qt::AlignVCenter, text[i]);
        y += spacing;
    }
}

}  // namespace qnav
