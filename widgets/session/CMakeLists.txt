# The session behind the window: the controller that runs the simulation on a frame clock, the
# LiveView that keeps the maze view, panels and charts in step with it, the ParameterEditing that
# carries the panels' edits to it, and its files.
add_library(qnav_session STATIC
  SimulationController.h SimulationController.cpp
  LiveView.h LiveView.cpp
  ParameterEditing.h ParameterEditing.cpp
  SessionFiles.h SessionFiles.cpp
  FailureReport.h FailureReport.cpp
  AppIdentity.h
)
target_link_libraries(qnav_session PUBLIC qnav_panels qnav_scene qnav_formats
                      PRIVATE qnav_warnings)
