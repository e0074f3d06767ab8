# The run's parameters: every field of a run in one struct, its defaults those of
# core/common/ParamDefaults.h. Header only, above the learner (whose kinds it names) and below
# everything that runs, reads or writes parameters: the runner and the configuration both use it,
# so the configuration no longer links the simulation for one header.
add_library(qnav_params INTERFACE)
target_sources(qnav_params INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/SimulationParams.h>)
target_link_libraries(qnav_params INTERFACE qnav_learning)
