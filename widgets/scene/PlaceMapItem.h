#pragma once
// A map of places drawn over the maze (core/runner/PlaceMap.h), one square per place: coloured
// by the state the encoding gives there ("what the robot can tell apart": one colour, one state,
// wherever it is), or by the greedy action's value with an arrow for the action itself (where
// the learned policy would turn, at the map's heading). Hovering a square names its state and
// values. Under the robot and its trail, over the floor.

#include "core/runner/PlaceMap.h"

#include <QGraphicsItem>

#include <functional>

namespace qnav {

class PlaceMapItem : public QGraphicsItem {
  public:
    enum class Colouring { States, Values };
    /// Names a place for its tooltip ("[1 3 2]: Q L 0.4, R 1.2, F -0.3").
    using Describe = std::function<QString(const PlaceSample&)>;

    PlaceMapItem();
    /// The map to draw, coloured as asked; `stateCount` spreads the states' colours.
    void setMap(PlaceMap map, Colouring colouring, int stateCount, Describe describe);
    const PlaceMap& map() const { return map_; }
    Colouring colouring() const { return colouring_; }
    /// The colour of state `state` of `stateCount` (distinct hues, neighbours far apart).
    static QColor stateColour(int state, int stateCount);
    /// The colour of greedy action `action` (0 L, 1 R, 2 F): its sonar side's.
    static QColor actionColour(int action);

    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  protected:
    void hoverMoveEvent(QGraphicsSceneHoverEvent* event) override;

  private:
    const PlaceSample* placeAt(const QPointF& pointM) const;

    PlaceMap map_;
    Colouring colouring_ = Colouring::States;
    int stateCount_ = 1;
    double valueLow_ = 0.0;   ///< the lowest greedy value of the map
    double valueSpan_ = 0.0;  ///< from it to the highest
    Describe describe_;
    QRectF bounds_;
};

}  // namespace qnav
