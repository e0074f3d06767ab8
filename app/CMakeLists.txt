# Thin mains: argument parsing and wiring. The command implementations live in qnav_cli_commands
# so that the mains stay a few lines.
add_library(qnav_cli_commands STATIC
  cli/CliCommands.h cli/CliCommands.cpp
  cli/CliSupport.h cli/CliSupport.cpp
  cli/ProgressBar.h cli/ProgressBar.cpp
  cli/SweepCommands.h cli/SweepCommands.cpp
)
target_link_libraries(qnav_cli_commands PUBLIC qnav_experiments CLI11::CLI11 PRIVATE qnav_warnings)
target_compile_definitions(qnav_cli_commands PRIVATE QNAV_VERSION="${PROJECT_VERSION}")

add_executable(qnav-cli cli/main.cpp)
target_link_libraries(qnav-cli PRIVATE qnav_cli_commands qnav_warnings)
# bin/, beside share/qnav (core/config/BundledMazes.cpp looks in ../share/qnav/mazes).
install(TARGETS qnav-cli RUNTIME DESTINATION bin)

if(QNAV_BUILD_GUI)
  add_executable(qnav gui/main.cpp)
  target_link_libraries(qnav PRIVATE qnav_shell qnav_warnings)
  install(TARGETS qnav RUNTIME DESTINATION bin)
endif()

# The classroom commands: reproduce, compare and scenarios. reproduce and compare draw their
# figures with the figures library (widgets/figures: docs/architecture.md lets the CLI link it
# and run Qt offscreen; never the window or the editor), so they exist only in a GUI build;
# without it they say so.
target_sources(qnav_cli_commands PRIVATE
  cli/ClassroomCommands.h cli/ClassroomCommands.cpp
  cli/FigureCommands.h cli/FigureCommands.cpp
)
if(QNAV_BUILD_GUI)
  target_sources(qnav_cli_commands PRIVATE
    cli/HeadlessQt.h cli/HeadlessQt.cpp
    cli/ReproduceCommand.cpp
    cli/CompareCommand.cpp
    cli/SweepFigures.cpp
  )
  target_link_libraries(qnav_cli_commands PRIVATE qnav_figures)
  target_compile_definitions(qnav_cli_commands PRIVATE QNAV_CLI_HAS_FIGURES)
else()
  target_sources(qnav_cli_commands PRIVATE cli/FigureCommandsUnavailable.cpp)
endif()
