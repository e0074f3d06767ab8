#include "widgets/editor/EditorTools.h"

#include "widgets/editor/EditorOverlayItem.h"
#include "widgets/editor/MazeCommands.h"
#include "widgets/editor/MazeDocument.h"
#include "widgets/scene/MazeView.h"
#include "widgets/scene/SceneDrawing.h"

#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>

#include <cmath>

namespace qnav {

namespace {
/// How far from an item a click still picks it, pixels.
constexpr double kPickTolerancePx = 6.0;
/// A press and release closer than this are a click, not a drag, pixels.
constexpr double kDragThresholdPx = 4.0;
constexpr double kAngleSnapDeg = 15.0;
/// Walls shorter than this are not made (a click on the same point), metres.
constexpr double kMinNewWallM = 0.005;

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double lengthSquared = ab.squaredNorm();
    const double t =
        lengthSquared > 0 ? std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
    return (p - (a + ab * t)).norm();
}
}  // namespace

EditorTools::EditorTools(MazeView* view, MazeDocument* document, QObject* parent)
    : QObject(parent),
      view_(view),
      viewport_(view->viewport()),
      document_(document),
      overlay_(new EditorOverlayItem(document)) {
    view_->scene()->addItem(overlay_);
    overlay_->setVisible(false);
    viewport_->installEventFilter(this);
    view_->installEventFilter(this);  // keys arrive at the view when it has the focus
    connect(document_, &MazeDocument::changed, this, [this] { overlay_->update(); });
    connect(document_, &MazeDocument::selectionChanged, this, [this] { overlay_->update(); });
}

// Qt drops an event filter when its object is destroyed; the view may already be gone here.
EditorTools::~EditorTools() = default;

void EditorTools::setActive(bool active) {
    active_ = active;
    overlay_->setVisible(active);
    view_->setDragMode(active ? QGraphicsView::NoDrag : QGraphicsView::ScrollHandDrag);
    view_->setFocusPolicy(Qt::StrongFocus);
    finishPolyline();
    gesture_ = Gesture::None;
}

void EditorTools::setTool(Tool tool) {
    if (tool == tool_)
        return;
    finishPolyline();
    gesture_ = Gesture::None;
    overlay_->clearPreview();
    tool_ = tool;
    view_->viewport()->setCursor(tool == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
    emit toolChanged(tool);
}

Vec2 EditorTools::worldAt(const QPointF& viewportPoint) const {
    const QPointF p = view_->mapToScene(viewportPoint.toPoint());
    return {p.x(), p.y()};
}

Vec2 EditorTools::snapped(const Vec2& pointM) const {
    if (!snapToGrid_ || gridStepM_ <= 0)
        return pointM;
    return {std::round(pointM.x() / gridStepM_) * gridStepM_,
            std::round(pointM.y() / gridStepM_) * gridStepM_};
}

Vec2 EditorTools::angleSnapped(const Vec2& anchorM, const Vec2& pointM) const {
    const Vec2 d = pointM - anchorM;
    const double length = d.norm();
    if (length == 0)
        return pointM;
    const double step = degToRad(kAngleSnapDeg);
    const double angle = std::round(std::atan2(d.y(), d.x()) / step) * step;
    // Keep the length on the grid step so that axis-aligned walls still end on grid points.
    const double snappedLength =
        snapToGrid_ && gridStepM_ > 0
            ? std::max(gridStepM_, std::round(length / gridStepM_) * gridStepM_)
            : length;
    return anchorM + unitVector(angle) * snappedLength;
}

double EditorTools::pixelsToMetres(double pixels) const {
    const double pixelsPerMetre = std::abs(view_->transform().m11());
    return pixels / (pixelsPerMetre > 0 ? pixelsPerMetre : 100.0);
}

std::optional<MazeItemRef> EditorTools::itemAt(const Vec2& pointM) const {
    const Maze& maze = document_->maze();
    const double tolerance = pixelsToMetres(kPickTolerancePx);
    std::optional<MazeItemRef> best;
    double bestDistance = tolerance;
    auto consider = [&](MazeItemRef::Kind kind, int index, double distance) {
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = MazeItemRef{kind, index};
        }
    };
    // The start first: it sits on top and is small, so it wins ties against what it overlaps.
    consider(MazeItemRef::Kind::Start, 0,
             std::max(0.0, (pointM - maze.start.positionM).norm() - 0.15));
    for (std::size_t i = 0; i < maze.cones.size(); ++i)
        consider(MazeItemRef::Kind::Cone, static_cast<int>(i),
                 std::max(0.0, (pointM - maze.cones[i].centerM).norm() - maze.cones[i].radiusM));
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        consider(MazeItemRef::Kind::Wall, static_cast<int>(i),
                 distanceToSegment(pointM, maze.walls[i].fromM, maze.walls[i].toM));
    if (best && bestDistance == 0)
        return best;
    for (std::size_t i = 0; i < maze.boxes.size(); ++i) {
        QPolygonF polygon;
        for (const auto& c : maze.boxes[i].corners())
            polygon << toQt(c);
        if (polygon.containsPoint(toQt(pointM), Qt::OddEvenFill))
            consider(MazeItemRef::Kind::Box, static_cast<int>(i), 0.0);
    }
    if (best)
        return best;
    if (maze.exit.contains(pointM))
        return MazeItemRef{MazeItemRef::Kind::Exit, 0};
    return std::nullopt;
}

void EditorTools::finishPolyline() {
    polylineM_.clear();
    overlay_->clearPreview();
}

void EditorTools::addWall(const Vec2& fromM, const Vec2& toM) {
    if ((toM - fromM).norm() < kMinNewWallM)
        return;
    Maze additions;
    additions.walls.push_back({fromM, toM});
    document_->undoStack()->push(new AddItemsCommand(document_, additions, tr("Add")));
}

void EditorTools::updatePolylinePreview(const Vec2& cursorM) {
    QPolygonF points;
    for (const auto& p : polylineM_)
        points << toQt(p);
    if (!polylineM_.empty())
        points << toQt(cursorM);
    overlay_->setPreviewPolyline(points);
}

bool EditorTools::eventFilter(QObject* watched, QEvent* event) {
    if (!active_)
        return false;
    const bool onViewport = watched == viewport_;
    switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonDblClick: {
            if (!onViewport)
                return false;
            auto* mouse = static_cast<QMouseEvent*>(event);
            if (mouse->button() != Qt::LeftButton)
                return false;
            view_->setFocus(Qt::MouseFocusReason);
            mousePressed(mouse, event->type() == QEvent::MouseButtonDblClick);
            return true;
        }
        case QEvent::MouseMove:
            if (onViewport)
                mouseMoved(static_cast<QMouseEvent*>(event));
            return false;  // the view still reports the cursor
        case QEvent::MouseButtonRelease: {
            if (!onViewport)
                return false;
            auto* mouse = static_cast<QMouseEvent*>(event);
            if (mouse->button() != Qt::LeftButton)
                return false;
            mouseReleased(mouse);
            return true;
        }
        case QEvent::KeyPress:
            return keyPressed(static_cast<QKeyEvent*>(event));
        default:
            return false;
    }
}

void EditorTools::mousePressed(QMouseEvent* event, bool doubleClick) {
    const Vec2 raw = worldAt(event->position());
    const Vec2 p = snapped(raw);
    const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
    pressM_ = p;
    pressedWithShift_ = shift;
    switch (tool_) {
        case Tool::Select: {
            const auto hit = itemAt(raw);
            if (!hit) {
                gesture_ = Gesture::RubberBand;
                pressM_ = raw;
                if (!shift)
                    document_->setSelection({});
                return;
            }
            MazeSelection selection = document_->selection();
            const bool selected =
                std::find(selection.begin(), selection.end(), *hit) != selection.end();
            if (shift) {
                if (selected)
                    std::erase(selection, *hit);
                else
                    selection.push_back(*hit);
                document_->setSelection(selection);
                gesture_ = Gesture::None;
                return;
            }
            if (!selected)
                document_->setSelection({*hit});
            pressedItem_ = hit;
            gesture_ = Gesture::MoveItems;
            appliedOffsetM_ = {0, 0};
            ++dragSerial_;
            return;
        }
        case Tool::Wall:
            if (doubleClick) {
                finishPolyline();
                gesture_ = Gesture::None;
                return;
            }
            gesture_ = Gesture::WallDrag;
            if (!polylineM_.empty() && shift)
                pressM_ = angleSnapped(polylineM_.back(), p);
            return;
        case Tool::Box:
        case Tool::Exit:
            gesture_ = Gesture::Rectangle;
            return;
        case Tool::Cone: {
            Maze additions;
            additions.cones.push_back({p, coneRadiusM_});
            document_->undoStack()->push(new AddItemsCommand(document_, additions, tr("Add")));
            gesture_ = Gesture::None;
            return;
        }
        case Tool::Start:
            gesture_ = Gesture::StartHeading;
            return;
    }
}

void EditorTools::mouseMoved(QMouseEvent* event) {
    const Vec2 raw = worldAt(event->position());
    const Vec2 p = snapped(raw);
    emit cursorTextChanged(
        tr("x %1 mm, y %2 mm").arg(std::lround(raw.x() * 1000)).arg(std::lround(raw.y() * 1000)));
    const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
    const bool dragged = (raw - pressM_).norm() > pixelsToMetres(kDragThresholdPx);
    switch (gesture_) {
        case Gesture::None:
            if (tool_ == Tool::Wall && !polylineM_.empty())
                updatePolylinePreview(shift ? angleSnapped(polylineM_.back(), p) : p);
            return;
        case Gesture::MoveItems: {
            const Vec2 offset = p - pressM_;
            const Vec2 delta = offset - appliedOffsetM_;
            if (delta.norm() < 1e-12)
                return;
            document_->undoStack()->push(
                new MoveItemsCommand(document_, document_->selection(), delta, dragSerial_));
            appliedOffsetM_ = offset;
            return;
        }
        case Gesture::RubberBand:
            overlay_->setPreviewRect(QRectF(toQt(pressM_), toQt(raw)), true);
            return;
        case Gesture::WallDrag: {
            if (!dragged && polylineM_.empty())
                return;
            const Vec2 anchor = polylineM_.empty() ? pressM_ : polylineM_.back();
            const Vec2 end = shift ? angleSnapped(anchor, p) : p;
            overlay_->setPreviewPolyline(QPolygonF{toQt(anchor), toQt(end)});
            return;
        }
        case Gesture::Rectangle:
            overlay_->setPreviewRect(QRectF(toQt(pressM_), toQt(p)), false);
            return;
        case Gesture::StartHeading:
            overlay_->setPreviewPolyline(QPolygonF{toQt(pressM_), toQt(raw)});
            return;
    }
}

void EditorTools::mouseReleased(QMouseEvent* event) {
    const Vec2 raw = worldAt(event->position());
    const Vec2 p = snapped(raw);
    const bool shift = event->modifiers().testFlag(Qt::ShiftModifier);
    const bool dragged =
        (p - pressM_).norm() > 0 && (raw - pressM_).norm() > pixelsToMetres(kDragThresholdPx);
    const Gesture gesture = gesture_;
    gesture_ = Gesture::None;
    switch (gesture) {
        case Gesture::None:
            return;
        case Gesture::MoveItems:
            // A click on one of several selected items, without moving, selects just that one.
            if (appliedOffsetM_.norm() == 0 && pressedItem_)
                document_->setSelection({*pressedItem_});
            return;
        case Gesture::RubberBand:
            overlay_->clearPreview();
            selectInRect(QRectF(toQt(pressM_), toQt(raw)).normalized(), pressedWithShift_);
            return;
        case Gesture::WallDrag:
            if (polylineM_.empty() && dragged) {
                // Press, drag, release: one segment on its own.
                addWall(pressM_, shift ? angleSnapped(pressM_, p) : p);
                overlay_->clearPreview();
                return;
            }
            if (polylineM_.empty()) {
                polylineM_.push_back(pressM_);
            } else {
                const Vec2 end = shift ? angleSnapped(polylineM_.back(), p) : p;
                addWall(polylineM_.back(), end);
                polylineM_.push_back(end);
            }
            updatePolylinePreview(polylineM_.back());
            return;
        case Gesture::Rectangle: {
            overlay_->clearPreview();
            const Vec2 lo = pressM_.cwiseMin(p), hi = pressM_.cwiseMax(p);
            if ((hi - lo).minCoeff() < kMinNewWallM)
                return;
            if (tool_ == Tool::Box) {
                Maze additions;
                additions.boxes.push_back({(lo + hi) / 2, hi - lo, 0.0});
                document_->undoStack()->push(new AddItemsCommand(document_, additions, tr("Add")));
            } else {
                document_->undoStack()->push(new SetExitCommand(document_, {lo, hi}));
            }
            return;
        }
        case Gesture::StartHeading: {
            overlay_->clearPreview();
            StartPose start = document_->maze().start;
            start.positionM = pressM_;
            const Vec2 d = raw - pressM_;
            if (d.norm() > pixelsToMetres(kDragThresholdPx)) {
                double heading = radToDeg(std::atan2(d.y(), d.x()));
                if (snapToGrid_ || shift)
                    heading = std::round(heading / kAngleSnapDeg) * kAngleSnapDeg;
                start.headingDeg = heading;
            }
            document_->undoStack()->push(new SetStartCommand(document_, start));
            return;
        }
    }
}

void EditorTools::selectInRect(const QRectF& rectM, bool add) {
    const Maze& maze = document_->maze();
    MazeSelection selection = add ? document_->selection() : MazeSelection{};
    auto inside = [&rectM](const Vec2& p) { return rectM.contains(toQt(p)); };
    for (std::size_t i = 0; i < maze.walls.size(); ++i)
        if (inside(maze.walls[i].fromM) && inside(maze.walls[i].toM))
            selection.push_back({MazeItemRef::Kind::Wall, static_cast<int>(i)});
    for (std::size_t i = 0; i < maze.boxes.size(); ++i)
        if (inside(maze.boxes[i].centerM))
            selection.push_back({MazeItemRef::Kind::Box, static_cast<int>(i)});
    for (std::size_t i = 0; i < maze.cones.size(); ++i)
        if (inside(maze.cones[i].centerM))
            selection.push_back({MazeItemRef::Kind::Cone, static_cast<int>(i)});
    if (inside(maze.start.positionM))
        selection.push_back({MazeItemRef::Kind::Start, 0});
    if (inside(maze.exit.minM) && inside(maze.exit.maxM))
        selection.push_back({MazeItemRef::Kind::Exit, 0});
    document_->setSelection(selection);
}

bool EditorTools::keyPressed(QKeyEvent* event) {
    const auto key = event->key();
    if (key == Qt::Key_Escape) {
        if (!polylineM_.empty() || gesture_ != Gesture::None) {
            finishPolyline();
            gesture_ = Gesture::None;
        } else {
            document_->setSelection({});
        }
        return true;
    }
    const MazeSelection selection = document_->selection();
    if (key == Qt::Key_Delete || key == Qt::Key_Backspace) {
        if (selection.empty())
            return false;
        document_->undoStack()->push(new DeleteItemsCommand(document_, selection));
        return true;
    }
    if (key == Qt::Key_D && event->modifiers().testFlag(Qt::ControlModifier)) {
        const Maze& maze = document_->maze();
        Maze copies;
        const double step = gridStepM_ > 0 ? gridStepM_ : 0.05;
        const Vec2 offset{step * 2, -step * 2};  // beside the original, so both stay visible
        for (const auto& item : selection) {
            const auto i = static_cast<std::size_t>(item.index);
            if (item.kind == MazeItemRef::Kind::Wall)
                copies.walls.push_back({maze.walls[i].fromM + offset, maze.walls[i].toM + offset});
            if (item.kind == MazeItemRef::Kind::Box) {
                copies.boxes.push_back(maze.boxes[i]);
                copies.boxes.back().centerM += offset;
            }
            if (item.kind == MazeItemRef::Kind::Cone) {
                copies.cones.push_back(maze.cones[i]);
                copies.cones.back().centerM += offset;
            }
        }
        if (!copies.walls.empty() || !copies.boxes.empty() || !copies.cones.empty())
            document_->undoStack()->push(new AddItemsCommand(document_, copies, tr("Duplicate")));
        return true;
    }
    Vec2 nudge{0, 0};
    if (key == Qt::Key_Left)
        nudge = {-1, 0};
    if (key == Qt::Key_Right)
        nudge = {1, 0};
    if (key == Qt::Key_Up)
        nudge = {0, 1};
    if (key == Qt::Key_Down)
        nudge = {0, -1};
    if (nudge.norm() > 0) {
        if (selection.empty())
            return false;
        const double step = gridStepM_ > 0 ? gridStepM_ : 0.05;
        // Every nudge is an entry of its own (a new serial), like every separate drag.
        document_->undoStack()->push(
            new MoveItemsCommand(document_, selection, nudge * step, ++dragSerial_));
        return true;
    }
    return false;
}

}  // namespace qnav
