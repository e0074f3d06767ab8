add_library(qnav_maze STATIC
  Maze.h Maze.cpp
  MazeJson.h MazeJson.cpp
  MazeValidator.h MazeValidator.cpp
  ReachabilityGrid.h ReachabilityGrid.cpp
  NarrowPassages.h NarrowPassages.cpp
  SparseCellIndex.h SparseCellIndex.cpp
  MazeGenerators.h MazeGenerators.cpp
  # Importers of other formats: the public API, one file per format, their shared support.
  MazeImporters.h MazeImporters.cpp
  MazeFileFormat.h MazeFileFormat.cpp
  MicromouseTextImporter.cpp
  MazBinaryImporter.cpp
  AriaMapImporter.cpp
  ImportIssueList.h ImportIssueList.cpp
  CellWalls.h
  GridMaze.h GridMaze.cpp
  TextLines.h TextLines.cpp
  SixSignificantDigits.h SixSignificantDigits.cpp
)
target_link_libraries(qnav_maze PUBLIC qnav_common qnav_robot nlohmann_json::nlohmann_json
                      PRIVATE qnav_warnings)
