# Figures as files: saving widgets and charts as PNG or SVG, the trajectory figure (Fig. 8), the
# paper's figures of `qnav-cli reproduce` and the comparison figure of `qnav-cli compare`. The CLI
# links this (and core), never the window or the editor.
add_library(qnav_figures STATIC
  FigureExport.h FigureExport.cpp
  TrajectoryFigure.h TrajectoryFigure.cpp
  ReproduceFigures.h ReproduceFigures.cpp
  ComparisonFigure.h ComparisonFigure.cpp
  SweepHeatMap.h SweepHeatMap.cpp
  SweepHeatMapView.h SweepHeatMapView.cpp
)
target_link_libraries(qnav_figures PUBLIC qnav_charts qnav_scene qnav_experiments Qt6::Svg
                      PRIVATE qnav_warnings)
