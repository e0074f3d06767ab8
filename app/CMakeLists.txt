# Thin mains: argument parsing and wiring. The command implementations live in qnav_cli_commands
# so that the mains stay a few lines.
add_library(qnav_cli_commands STATIC
  cli/CliCommands.h cli/CliCommands.cpp
  cli/ProgressBar.h cli/ProgressBar.cpp
)
target_link_libraries(qnav_cli_commands PUBLIC qnav_sim CLI11::CLI11 PRIVATE qnav_warnings)
target_compile_definitions(qnav_cli_commands PRIVATE QNAV_VERSION="${PROJECT_VERSION}")

add_executable(qnav-cli cli/main.cpp)
target_link_libraries(qnav-cli PRIVATE qnav_cli_commands qnav_warnings)

if(QNAV_BUILD_GUI)
  add_executable(qnav gui/main.cpp)
  target_link_libraries(qnav PRIVATE qnav_widgets qnav_warnings)
endif()
