# Configuration: the one parameter registry, the named presets, the classroom scenarios and the
# layering of parameter sources (defaults, preset, config file, --set).
add_library(qnav_config STATIC
  ParamRegistry.h ParamRegistry.cpp
  Presets.h Presets.cpp
  Scenarios.h Scenarios.cpp
  ParamSources.h ParamSources.cpp
  BundledMazes.h BundledMazes.cpp
)
target_link_libraries(qnav_config PUBLIC qnav_params nlohmann_json::nlohmann_json
                      PRIVATE qnav_warnings)
target_compile_definitions(qnav_config PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}")
