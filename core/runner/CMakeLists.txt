# The episode runner: the step record and history, and the Simulation that runs
# docs/algorithm.md step by step, handing each part its share of the run's parameters.
add_library(qnav_runner STATIC
  StepRecord.h
  History.h History.cpp
  EpisodeOutcome.h EpisodeOutcome.cpp
  QTableCursor.h QTableCursor.cpp
  RunJournal.h RunJournal.cpp
  Simulation.h Simulation.cpp
  StepReplay.h StepReplay.cpp
  StepRecreator.h StepRecreator.cpp
  PlaceMap.h PlaceMap.cpp
)
target_link_libraries(qnav_runner PUBLIC qnav_environment qnav_params PRIVATE qnav_warnings)
