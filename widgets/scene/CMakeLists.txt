# The maze in a QGraphicsScene (metres, y up in the view): walls, boxes, cones, exit and start,
# the robot with its sonar cones and rings, the trail coloured by time, and the greedy action and
# Q-row drawn on the robot (PolicyOverlay).
add_library(qnav_scene STATIC
  RobotItem.h RobotItem.cpp
  PolicyOverlay.h PolicyOverlay.cpp
  TrailItem.h TrailItem.cpp
  PlaceMapItem.h PlaceMapItem.cpp
  MazeScene.h MazeScene.cpp
  MazeView.h MazeView.cpp
  SceneDrawing.h
)
target_link_libraries(qnav_scene PUBLIC qnav_maze qnav_robot qnav_learning qnav_text Qt6::Widgets
                      PRIVATE qnav_warnings)
