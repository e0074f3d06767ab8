# The episode runner and everything around it: parameters, presets, history, writers, batches.
add_library(qnav_sim STATIC
  SimulationParams.h
  ParamRegistry.h ParamRegistry.cpp
  Presets.h Presets.cpp
  StepRecord.h
  History.h History.cpp
  Simulation.h Simulation.cpp
  StepsCsvWriter.h StepsCsvWriter.cpp
  RunSummary.h RunSummary.cpp
  BatchRunner.h BatchRunner.cpp
  ExperimentConfig.h ExperimentConfig.cpp
  QTableIo.h QTableIo.cpp
  ExperimentFile.h ExperimentFile.cpp
  Statistics.h Statistics.cpp
  RunAnalysis.h RunAnalysis.cpp
  Scenarios.h Scenarios.cpp
  PaperReport.h PaperReport.cpp
  Comparison.h Comparison.cpp
)
target_link_libraries(qnav_sim PUBLIC qnav_learning qnav_physics qnav_maze Threads::Threads
                      PRIVATE qnav_warnings)
