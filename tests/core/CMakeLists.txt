qnav_core_test(test_core_common common/RngTest.cpp common/NumberFormatTest.cpp common/AtomicFileSetTest.cpp
               common/ChunkedLogTest.cpp)
qnav_core_test(test_core_robot robot/SonarModelTest.cpp)
qnav_core_test(test_core_maze maze/MazeJsonTest.cpp maze/MazeValidatorTest.cpp maze/MazeGeneratorsTest.cpp
               maze/MazeImportersTest.cpp)
qnav_core_test(test_core_physics physics/PhysicsWorldTest.cpp)
qnav_core_test(test_core_learning learning/StateEncoderTest.cpp learning/RewardTablesTest.cpp
               learning/ActionPolicyTest.cpp learning/TemporalDifferenceTest.cpp)
qnav_core_test(test_core_sim sim/SimulationTest.cpp sim/ParamRegistryTest.cpp sim/ReplayTest.cpp
               sim/BatchRunnerTest.cpp sim/CliTest.cpp)
target_link_libraries(test_core_physics PRIVATE qnav_physics)
add_dependencies(test_core_sim qnav-cli)
# Issue 5: reproducing the paper, comparisons and classroom scenarios.
qnav_core_test(test_core_classroom sim/StatisticsTest.cpp sim/RunAnalysisTest.cpp sim/ScenariosTest.cpp
               sim/PaperReportTest.cpp sim/ComparisonTest.cpp sim/ClassroomCliTest.cpp)
add_dependencies(test_core_classroom qnav-cli)
if(QNAV_BUILD_GUI)
  target_compile_definitions(test_core_classroom PRIVATE QNAV_FIGURE_COMMANDS=1)
endif()
