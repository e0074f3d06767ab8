# The files of one run: steps.csv, the Q-table (CSV and JSON, read and write), the experiment file
# and summary.json.
add_library(qnav_formats STATIC
  StepsCsv.h StepsCsv.cpp
  QTableFiles.h QTableFiles.cpp
  ExperimentFile.h ExperimentFile.cpp
  SavedRun.h SavedRun.cpp
  RunSummary.h RunSummary.cpp
)
target_link_libraries(qnav_formats PUBLIC qnav_runner qnav_config PRIVATE qnav_warnings)
