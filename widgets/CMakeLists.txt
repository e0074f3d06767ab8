# Qt Widgets and Qt Charts on top of the core: views, models, panels, the controller and files.
add_library(qnav_widgets STATIC
  SimulationController.h SimulationController.cpp
  RobotItem.h RobotItem.cpp
  TrailItem.h TrailItem.cpp
  MazeScene.h MazeScene.cpp
  MazeView.h MazeView.cpp
  QTableModel.h QTableModel.cpp
  RewardTableModel.h RewardTableModel.cpp
  MinMaxDownsampler.h MinMaxDownsampler.cpp
  HistorySeries.h HistorySeries.cpp
  PlotLineLayer.h PlotLineLayer.cpp
  NiceNumbers.h
  HistoryCharts.h HistoryCharts.cpp
  StepRangeChartView.h StepRangeChartView.cpp
  QSeriesToggles.h QSeriesToggles.cpp
  ParametersPanel.h ParametersPanel.cpp
  DecisionText.h DecisionText.cpp
  FigureExport.h FigureExport.cpp
  TrajectoryFigure.h TrajectoryFigure.cpp
  ReproduceFigures.h ReproduceFigures.cpp
  ComparisonFigure.h ComparisonFigure.cpp
  ClassroomMenus.h ClassroomMenus.cpp
  LiveView.h LiveView.cpp
  SessionFiles.h SessionFiles.cpp
  MainWindow.h MainWindow.cpp
  GuiApp.h GuiApp.cpp
  ${PROJECT_SOURCE_DIR}/resources/qnav.qrc
)
target_link_libraries(qnav_widgets PUBLIC qnav_sim Qt6::Widgets Qt6::Charts Qt6::Svg PRIVATE qnav_warnings)
target_compile_definitions(qnav_widgets PRIVATE QNAV_DEFAULT_MAZE="${QNAV_MAZE_DIR}/spiral.json"
                           QNAV_VERSION="${PROJECT_VERSION}")

# The maze editor, in its own folder.
add_subdirectory(editor)
