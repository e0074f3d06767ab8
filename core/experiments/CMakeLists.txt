# Many runs and what they show: batches over seeds, comparisons of parameter sets, statistics,
# the analysis of one run against the paper's claims and the paper report.
add_library(qnav_experiments STATIC
  Batch.h Batch.cpp
  SweepGrid.h SweepGrid.cpp
  Sweep.h Sweep.cpp
  SweepJournal.h SweepJournal.cpp
  SweepResults.h SweepResults.cpp
  Statistics.h Statistics.cpp
  OutcomeSummary.h OutcomeSummary.cpp
  Comparison.h Comparison.cpp
  RunAnalysis.h RunAnalysis.cpp
  PaperFigureCsv.h PaperFigureCsv.cpp
  PaperFindings.h PaperFindings.cpp
  PaperVerdicts.h PaperVerdicts.cpp
  PaperReportMarkdown.h PaperReportMarkdown.cpp
)
target_link_libraries(qnav_experiments PUBLIC qnav_formats Threads::Threads PRIVATE qnav_warnings)
