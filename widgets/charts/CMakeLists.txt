# The paper's figures as Qt Charts fed from the run's history: downsampled series, the cached
# line layer, one chart class per figure (HistoryChart and its subclasses) and the set the window
# shows (HistoryCharts), their step-range zoom, the Fig. 10 toggle grid and the chart tabs.
add_library(qnav_charts STATIC
  MinMaxDownsampler.h MinMaxDownsampler.cpp
  EpisodeOutcomes.h EpisodeOutcomes.cpp
  HistorySeries.h HistorySeries.cpp
  PlotLineLayer.h PlotLineLayer.cpp
  NiceNumbers.h
  AxisRange.h AxisRange.cpp
  StepAxis.h StepAxis.cpp
  HistoryChart.h HistoryChart.cpp
  AllActionValuesChart.h AllActionValuesChart.cpp
  ChosenStatesChart.h ChosenStatesChart.cpp
  ActionHistoryChart.h ActionHistoryChart.cpp
  LearningCurveChart.h LearningCurveChart.cpp
  TauRewardChart.h TauRewardChart.cpp
  HistoryCharts.h HistoryCharts.cpp
  StepRangeChartView.h StepRangeChartView.cpp
  ActionValueToggleGrid.h ActionValueToggleGrid.cpp
)
target_link_libraries(qnav_charts PUBLIC qnav_runner qnav_text Qt6::Widgets Qt6::Charts
                      PRIVATE qnav_warnings)
