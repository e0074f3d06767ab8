qnav_core_test(test_core_common common/RngTest.cpp common/NumberFormatTest.cpp common/AtomicFileSetTest.cpp
               common/ChunkedLogTest.cpp common/TextPlaceTest.cpp common/JsonDomBuilderTest.cpp
               common/JsonTextTest.cpp common/ProgressEstimateTest.cpp
               common/FingerprintTest.cpp common/FileBytesTest.cpp
               common/ParallelWorkTest.cpp)
qnav_core_test(test_core_robot robot/SonarModelTest.cpp)
qnav_core_test(test_core_maze maze/LoadResultChecks.h maze/GridEdges.h maze/ImportSamples.h
               maze/MazeJsonTest.cpp
               maze/MazeValidatorTest.cpp maze/MazeGeneratorsTest.cpp maze/SixSignificantDigitsTest.cpp
               maze/MicromouseTextImporterTest.cpp maze/MazBinaryImporterTest.cpp
               maze/AriaMapImporterTest.cpp maze/MazeImportersTest.cpp)
qnav_core_test(test_core_physics physics/PhysicsWorldTest.cpp physics/FastPathEquivalenceTest.cpp)
target_link_libraries(test_core_physics PRIVATE qnav_physics)
qnav_core_test(test_core_environment environment/NavigationEnvTest.cpp)
qnav_core_test(test_core_learning learning/StateEncoderTest.cpp learning/RewardTablesTest.cpp
               learning/ActionPolicyTest.cpp learning/TemporalDifferenceTest.cpp learning/AgentTest.cpp
               learning/EligibilityTracesTest.cpp learning/LinearFeaturesTest.cpp
               learning/NeuralQTest.cpp)
qnav_core_test(test_core_runner runner/SimulationTest.cpp runner/QTableCursorTest.cpp
               runner/StepReplayTest.cpp runner/LearnersTest.cpp runner/PlaceMapTest.cpp)
qnav_core_test(test_core_config config/ParamRegistryTest.cpp config/ScenariosTest.cpp
               config/ParamTimingTest.cpp)
qnav_core_test(test_core_formats formats/StepsCsvReplayTest.cpp formats/GoldenStepsCsvTest.cpp
               formats/QTableFilesTest.cpp formats/ExperimentFileTest.cpp formats/SavedRunTest.cpp
               formats/LinearStepsCsvReplayTest.cpp)
qnav_core_test(test_core_experiments experiments/StatisticsTest.cpp experiments/RunAnalysisTest.cpp
               experiments/PaperReportTest.cpp experiments/PaperVerdictsTest.cpp experiments/ComparisonTest.cpp experiments/BatchTest.cpp
               experiments/SweepTest.cpp)
