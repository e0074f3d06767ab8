#pragma once
// The maze editor's tools, driven by the mouse and keyboard events of the maze view's viewport
// (an event filter): Select/Move, Wall, Box, Cone, Start pose and Exit region. Each finished
// gesture pushes one undo command on the document; while a gesture is under way the overlay shows
// a preview. Points snap to the grid unless snapping is off.

#include "core/maze/Maze.h"
#include "widgets/editor/MazeItemRef.h"

#include <QObject>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>

#include <optional>

class QKeyEvent;
class QMouseEvent;

namespace qnav {

class EditorOverlayItem;
class MazeDocument;
class MazeView;

class EditorTools : public QObject {
    Q_OBJECT
  public:
    enum class Tool { Select, Wall, Box, Cone, Start, Exit };

    /// Filters `view`'s viewport; the overlay is added to the view's scene and owned by it.
    EditorTools(MazeView* view, MazeDocument* document, QObject* parent = nullptr);
    ~EditorTools() override;

    /// Only while active do the tools take the mouse (and the view stops panning on drag).
    void setActive(bool active);
    Tool tool() const { return tool_; }
    void setTool(Tool tool);
    double gridStepM() const { return gridStepM_; }
    void setGridStepM(double stepM) { gridStepM_ = stepM; }
    bool snapToGrid() const { return snapToGrid_; }
    void setSnapToGrid(bool on) { snapToGrid_ = on; }
    double coneRadiusM() const { return coneRadiusM_; }
    void setConeRadiusM(double radiusM) { coneRadiusM_ = radiusM; }

    /// The item under a world point, the nearest within a few pixels; nothing if none.
    std::optional<MazeItemRef> itemAt(const Vec2& pointM) const;
    /// Ends the wall polyline being drawn, if any.
    void finishPolyline();

  signals:
    void toolChanged(Tool tool);
    /// The cursor is over this world point: "x 1234 mm, y -50 mm".
    void cursorTextChanged(const QString& text);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    enum class Gesture { None, MoveItems, RubberBand, WallDrag, Rectangle, StartHeading };
    void mousePressed(QMouseEvent* event, bool doubleClick);
    void mouseMoved(QMouseEvent* event);
    void mouseReleased(QMouseEvent* event);
    bool keyPressed(QKeyEvent* event);
    Vec2 worldAt(const QPointF& viewportPoint) const;
    Vec2 snapped(const Vec2& pointM) const;
    /// `pointM` moved so that the segment from `anchorM` is a multiple of 15 degrees.
    Vec2 angleSnapped(const Vec2& anchorM, const Vec2& pointM) const;
    double pixelsToMetres(double pixels) const;
    void addWall(const Vec2& fromM, const Vec2& toM);
    void selectInRect(const QRectF& rectM, bool add);
    void updatePolylinePreview(const Vec2& cursorM);

    MazeView* view_;
    /// The view's viewport, kept from the start: while the view is being destroyed its children
    /// still send events here, and asking the half-destroyed view for its viewport is undefined.
    QWidget* viewport_;
    MazeDocument* document_;
    EditorOverlayItem* overlay_;
    bool active_ = false;
    Tool tool_ = Tool::Select;
    double gridStepM_ = 0.05;
    bool snapToGrid_ = true;
    double coneRadiusM_ = 0.12;

    Gesture gesture_ = Gesture::None;
    Vec2 pressM_{0, 0};          ///< snapped press point
    Vec2 appliedOffsetM_{0, 0};  ///< of the move drag so far
    int dragSerial_ = 0;
    bool pressedWithShift_ = false;
    std::optional<MazeItemRef> pressedItem_;  ///< under the press of a move drag
    std::vector<Vec2> polylineM_;             ///< the wall polyline being drawn by clicks
};

}  // namespace qnav
