#pragma once
// A sweep's heat map on screen (the GUI's sweep dialog): the same painting as the files, scaled
// to fit the widget, redrawn as cells arrive; a click on a cell says which.

#include "widgets/figures/SweepHeatMap.h"

#include <QWidget>

namespace qnav {

class SweepHeatMapView : public QWidget {
    Q_OBJECT
  public:
    explicit SweepHeatMapView(QWidget* parent = nullptr);
    void setData(const SweepHeatMapData& data);
    const SweepHeatMapData& data() const { return data_; }
    void setMeasure(SweepMeasure measure);
    SweepMeasure measure() const { return measure_; }
    /// The cell under `point` (widget coordinates), if any.
    std::optional<std::size_t> cellAt(const QPointF& point) const;
    /// The centre of `cell` in widget coordinates (for tests and tooltips).
    std::optional<QPointF> centreOf(std::size_t cell) const;
    QSize sizeHint() const override;

  signals:
    void cellClicked(std::size_t cell);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

  private:
    /// Natural size -> widget: a uniform scale and an offset that centres the map.
    QTransform toWidget() const;

    SweepHeatMapData data_;
    SweepMeasure measure_ = SweepMeasure::EscapeRate;
};

}  // namespace qnav
