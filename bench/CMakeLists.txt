# Google Benchmark programs; not part of scripts/test.sh (run scripts/bench.sh).
add_executable(qnav-bench SimulationBench.cpp ValidationBench.cpp SessionFileBench.cpp
               LearnerBench.cpp)
target_link_libraries(qnav-bench PRIVATE qnav_experiments box2d::box2d benchmark::benchmark qnav_warnings)
target_include_directories(qnav-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(qnav-bench PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}")

if(QNAV_BUILD_GUI)
  add_executable(qnav-gui-bench GuiBench.cpp)
  target_link_libraries(qnav-gui-bench PRIVATE qnav_shell benchmark::benchmark qnav_warnings)
  target_include_directories(qnav-gui-bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(qnav-gui-bench PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}")
endif()
