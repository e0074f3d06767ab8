# The episode runner: the parameters struct, the step record and history, and the Simulation that
# runs docs/algorithm.md step by step.
add_library(qnav_runner STATIC
  SimulationParams.h
  StepRecord.h
  History.h History.cpp
  EpisodeOutcome.h EpisodeOutcome.cpp
  QTableCursor.h QTableCursor.cpp
  RunJournal.h RunJournal.cpp
  Simulation.h Simulation.cpp
  StepReplay.h StepReplay.cpp
  StepRecreator.h StepRecreator.cpp
)
target_link_libraries(qnav_runner PUBLIC qnav_environment qnav_learning PRIVATE qnav_warnings)
