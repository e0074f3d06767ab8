add_library(qnav_common STATIC
  Rng.h Rng.cpp
  NumberFormat.h NumberFormat.cpp
  AtomicFileSet.h AtomicFileSet.cpp
  Geometry.h
  GroupedDistances.h
  Action.h Action.cpp
  ChunkedLog.h
  MappedChunkStore.h MappedChunkStore.cpp
  Fingerprint.h
  NameTable.h
  Issues.h Issues.cpp
  TextPlace.h TextPlace.cpp
  JsonDomBuilder.h JsonDomBuilder.cpp
  JsonText.h JsonText.cpp
  ProgressEstimate.h ProgressEstimate.cpp
  FileBytes.h FileBytes.cpp
  ParallelWork.h ParallelWork.cpp
)
target_include_directories(qnav_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(qnav_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE Threads::Threads qnav_warnings)
