# The session behind the window: the controller that runs the simulation on a frame clock, the
# RunTimeline (live, or a recorded step replayed) and the RunPresenter that shows that moment in
# the maze view, panels and charts, the ParameterEditing that carries the panels' edits to it,
# and its files.
add_library(qnav_session STATIC
  SimulationController.h SimulationController.cpp
  RunTimeline.h RunTimeline.cpp
  RunPresenter.h RunPresenter.cpp
  ParameterEditing.h ParameterEditing.cpp
  SessionFiles.h SessionFiles.cpp
  HistoryBudget.h HistoryBudget.cpp
  FailureReport.h FailureReport.cpp
  AppIdentity.h
)
target_link_libraries(qnav_session PUBLIC qnav_panels qnav_scene qnav_formats
                      PRIVATE qnav_warnings)
