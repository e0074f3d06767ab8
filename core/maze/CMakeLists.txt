add_library(qnav_maze STATIC
  Maze.h Maze.cpp
  MazeIssue.h MazeIssue.cpp
  MazeJson.h MazeJson.cpp
  MazeValidator.h MazeValidator.cpp
  ReachabilityGrid.h ReachabilityGrid.cpp
  NarrowPassages.h NarrowPassages.cpp
  MazeGenerators.h MazeGenerators.cpp
  MazeImporters.h MazeImporters.cpp
)
target_link_libraries(qnav_maze PUBLIC qnav_common qnav_robot nlohmann_json::nlohmann_json
                      PRIVATE qnav_warnings)
