#pragma once
// The AmigoBot drawn in world coordinates (metres, y up): octagon body with its heading, the six
// front sonar cones as 30 degree wedges cut at the measured range and coloured by the paper's
// Fig. 3 groups (left, front, right), the rear units greyed, each ray's hit point, the sub-health
// and protection rings lit when they trigger, and a flash on a collision or a backward move.

#include "core/common/Geometry.h"
#include "core/robot/SonarModel.h"

#include <QColor>
#include <QElapsedTimer>
#include <QGraphicsItem>

namespace qnav {

struct RobotSnapshot {
    Pose2 pose;
    SonarScan scan;
    bool subHealth = false;   ///< a reading is below subhealth_mm
    bool protection = false;  ///< a reading is below protect_mm
    double subHealthMm = 300.0;
    double protectMm = 170.0;
    int sonarRays = 5;
};

class RobotItem : public QGraphicsItem {
  public:
    RobotItem();
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    void setSnapshot(const RobotSnapshot& snapshot);
    /// What is drawn now.
    const RobotSnapshot& snapshot() const { return snapshot_; }
    /// Starts a short flash of `color` (red: collision, orange: backward move).
    void flash(const QColor& color);
    /// True while a flash is fading (the view keeps repainting until it ends).
    bool flashing() const;
    void setShowCones(bool on);
    void setShowRays(bool on);
    void setShowRings(bool on);
    /// Line widths scale for presentation mode.
    void setLineScale(double scale);

    static QColor groupColor(int unitIndex);

  private:
    RobotSnapshot snapshot_;
    QColor flashColor_;
    QElapsedTimer flashClock_;
    bool showCones_ = true;
    bool showRays_ = true;
    bool showRings_ = true;
    double lineScale_ = 1.0;
};

}  // namespace qnav
