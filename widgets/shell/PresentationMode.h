#pragma once
// Presentation mode for a classroom projector: the window full screen with a layout of its own
// (a large maze view, the whole Q-table, This step and the charts, one chart at a time; the other
// docks folded away, each still in the View menu), larger fonts everywhere, thicker lines in the
// maze view and the charts; and back to exactly the fonts, lines, docks and window state it found.

#include <QByteArray>
#include <QDockWidget>
#include <QFont>
#include <QObject>
#include <QPointer>
#include <QSize>

#include <utility>
#include <vector>

class QMainWindow;

namespace qnav {

class HistoryCharts;
class RunPresenter;
class MazeScene;

class PresentationMode : public QObject {
    Q_OBJECT
  public:
    /// Acts on `window` (which owns this object), its maze scene, its charts and the live view
    /// that redraws them; all must outlive this object.
    PresentationMode(QMainWindow* window, MazeScene* scene, HistoryCharts* charts,
                     RunPresenter* presenter);

    /// Whether the mode is on.
    bool isOn() const { return on_; }

  public slots:
    /// Turns the mode on or off (nothing when it already is).
    void setOn(bool on);

  private:
    QMainWindow* window_;
    MazeScene* scene_;
    HistoryCharts* charts_;
    RunPresenter* presenter_;
    bool on_ = false;
    // What turning the mode on found, to be put back.
    QFont savedFont_;
    Qt::WindowStates savedWindowState_;
    QByteArray savedDocks_;  ///< QMainWindow::saveState()
    /// Each dock's minimum size before: the large fonts raise them.
    std::vector<std::pair<QPointer<QDockWidget>, QSize>> savedDockMinimums_;
    QByteArray savedGeometry_;  ///< QWidget::saveGeometry()

    /// The projector's docks: the Q-table and This step at the right, the charts below.
    void arrangeDocks();
    void restoreDockMinimums();
};

}  // namespace qnav
