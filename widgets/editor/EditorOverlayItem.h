#pragma once
// Drawn over the maze while editing: highlights of the selected items and the preview of what a
// tool is drawing (a wall polyline, a rectangle, a rubber band, a heading). It reads the document
// and owns no maze data.

#include <QGraphicsItem>
#include <QPolygonF>
#include <QRectF>

namespace qnav {

class MazeDocument;

class EditorOverlayItem : public QGraphicsItem {
  public:
    explicit EditorOverlayItem(const MazeDocument* document);

    /// An open polyline being drawn (world metres); empty for none.
    void setPreviewPolyline(const QPolygonF& pointsM);
    /// A rectangle being dragged (box, exit or rubber band); null for none.
    void setPreviewRect(const QRectF& rectM, bool rubberBand);
    void clearPreview();

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

  private:
    const MazeDocument* document_;
    QPolygonF previewPolyline_;
    QRectF previewRect_;
    bool rubberBand_ = false;
};

}  // namespace qnav
