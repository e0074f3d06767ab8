# The window's panels, which know the core and the charts but not the running session: the
# parameter editors, the Q-table and reward-table models and views, the chart tabs and the
# "This step" text, the loaded scenario and its run's figures.
add_library(qnav_panels STATIC
  TableViews.h TableViews.cpp
  ActionValueSnapshot.h ActionValueSnapshot.cpp
  ActionValueTableModel.h ActionValueTableModel.cpp
  RewardTableModel.h RewardTableModel.cpp
  RewardTablesPanel.h RewardTablesPanel.cpp
  ParametersPanel.h ParametersPanel.cpp
  ChartsPanel.h ChartsPanel.cpp
  DecisionText.h DecisionText.cpp
  StateLegend.h StateLegend.cpp
  ScenarioPanel.h ScenarioPanel.cpp
  CoreText.h
)
target_link_libraries(qnav_panels PUBLIC qnav_charts qnav_config Qt6::Widgets PRIVATE qnav_warnings)
