# The learner: states, rewards, policies and update rules. Knows nothing of Box2D or sonar rays:
# it sees three distances in millimetres.
add_library(qnav_learning STATIC
  StateEncoder.h StateEncoder.cpp
  RewardTables.h RewardTables.cpp
  QTable.h QTable.cpp
  ActionPolicy.h ActionPolicy.cpp
  TemporalDifference.h TemporalDifference.cpp
  EligibilityTraces.h EligibilityTraces.cpp
  LinearFeatures.h LinearFeatures.cpp
  ValueRows.h ValueRows.cpp
  NeuralQ.h NeuralQ.cpp
  Agent.h Agent.cpp
)
target_link_libraries(qnav_learning PUBLIC qnav_common PRIVATE qnav_warnings)
