#pragma once
// A QGraphicsView of a MazeScene with y up, wheel zoom about the cursor, drag to pan, fit to maze,
// and a half-metre grid in the background.

#include <QGraphicsView>

namespace qnav {

class MazeScene;

class MazeView : public QGraphicsView {
    Q_OBJECT
  public:
    explicit MazeView(MazeScene* scene, QWidget* parent = nullptr);
    void setShowGrid(bool on);

  public slots:
    void fitToMaze();
    void zoomIn();
    void zoomOut();

  signals:
    /// The cursor is over this world point (metres).
    void cursorMoved(QPointF worldM);

  protected:
    void wheelEvent(QWheelEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    void zoomBy(double factor);
    MazeScene* mazeScene_;
    bool showGrid_ = true;
    bool userZoomed_ = false;
};

}  // namespace qnav
