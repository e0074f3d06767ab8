#pragma once
// The maze drawn in world coordinates (metres; the view flips y so that +y is up): walls, boxes,
// cones, the exit region and the start pose, plus the robot and its trail. Rebuilt from the maze
// value whenever it changes; the scene never owns the maze.

#include "core/maze/Maze.h"
#include "widgets/scene/PlaceMapItem.h"
#include "widgets/scene/PolicyOverlay.h"
#include "widgets/scene/RobotItem.h"
#include "widgets/scene/TrailItem.h"

#include <QGraphicsScene>

namespace qnav {

class MazeScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit MazeScene(QObject* parent = nullptr);

    void setMaze(const Maze& maze);
    /// The maze's bounds with a margin, for fit-to-view.
    QRectF mazeRect() const { return mazeRect_; }
    RobotItem* robot() { return robot_; }
    TrailItem* trail() { return trail_; }
    /// The map of places over the maze (hidden until the View menu asks for one).
    PlaceMapItem* placeMap() { return placeMap_; }
    void setLineScale(double scale);

    /// The greedy action's arrows on the robot and the card with the state's Q-row (off at
    /// first: a View menu toggle).
    void setShowPolicy(bool on);
    bool showsPolicy() const;
    /// The state and Q-row to show, beside the robot.
    void setPolicy(const PolicyOverlayValues& values);
    /// Keeps the card beside the robot (call after each robot()->setSnapshot()).
    void robotMoved();
    const ActionValueCard* actionValueCard() const { return actionValueCard_; }
    /// Puts the card where it fits in `view` (ActionValueCard::fitIn).
    void fitActionValueCardIn(const QGraphicsView& view) { actionValueCard_->fitIn(view); }

  private:
    void clearMazeItems();
    std::vector<QGraphicsItem*> mazeItems_;
    RobotItem* robot_ = nullptr;
    TrailItem* trail_ = nullptr;
    PlaceMapItem* placeMap_ = nullptr;
    GreedyActionArrows* greedyArrows_ = nullptr;
    ActionValueCard* actionValueCard_ = nullptr;
    QRectF mazeRect_;
    double lineScale_ = 1.0;
    Maze maze_;
};

}  // namespace qnav
