#pragma once
// The learner's view of the current state drawn on the world itself, as the demos teachers like
// do (REINFORCEjs draws values and the policy on the grid): an arrow on the robot for each greedy
// action of the state it is in (F ahead, L and R curving to that side; every tied action when
// several share the largest Q-value, as the Q-table's stars do), and beside the robot a small
// card with the state and its Q-row. A toggle of the View menu; off, nothing is drawn.
//
// The arrows turn with the robot (a child of the RobotItem, in metres); the card keeps its size
// and stays upright at any zoom (it ignores the view's transformations) and sits just beyond the
// robot's body, up and to the right, or on the other side where that would leave the view.

#include "core/common/Action.h"
#include "core/common/Geometry.h"

#include <QCoreApplication>
#include <QGraphicsItem>
#include <QPointF>
#include <QString>

#include <array>

class QGraphicsView;

namespace qnav {

class RobotItem;

/// What the overlay shows: the state the robot is in and its row of the Q-table.
struct PolicyOverlayValues {
    bool known = false;  ///< false: no state (nothing drawn)
    QString stateLabel;  ///< "[1 3 2]"
    /// stateLabel is the card's whole title ("this observation": a learner without states).
    bool titleIsOwn = false;
    std::array<double, kLearnedActionCount> q{};  ///< Q(s, L), Q(s, R), Q(s, F)

    /// Whether `action` has the largest Q-value of the row (ties: every one of them).
    bool isGreedy(Action action) const;
};

/// The arrows, drawn in the robot's frame (x ahead, metres).
class GreedyActionArrows : public QGraphicsItem {
  public:
    explicit GreedyActionArrows(RobotItem* robot);
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void setValues(const PolicyOverlayValues& values);
    void setLineScale(double scale);

  private:
    PolicyOverlayValues values_;
    double lineScale_ = 1.0;
};

/// The card: the state and its Q-row, the greedy values in bold with a star.
class ActionValueCard : public QGraphicsItem {
    Q_DECLARE_TR_FUNCTIONS(ActionValueCard)
  public:
    ActionValueCard();
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void setValues(const PolicyOverlayValues& values);
    /// Puts the card beside a robot at `pose`: up and to the right of it, or on the side(s)
    /// where it fits in the view (see fitIn).
    void followRobot(const Pose2& pose);
    /// Moves the card to the robot's left and/or below it where up and to the right would leave
    /// `view`'s viewport (a robot near the view's right or top edge).
    void fitIn(const QGraphicsView& view);
    /// The card's lines as drawn (for tests and accessibility): state, then L, R and F.
    QStringList lines() const;

  private:
    QSizeF textSize() const;
    void place();
    PolicyOverlayValues values_;
    QPointF robotM_;
    bool toLeft_ = false;
    bool below_ = false;
};

}  // namespace qnav
