# The programs as a user runs them: qnav-cli's commands, exit codes and files; qnav's command line.
qnav_core_test(test_app_cli cli/CliTest.cpp cli/ClassroomCliTest.cpp cli/SweepCliTest.cpp
               cli/SessionCliTest.cpp cli/GenerateCliTest.cpp
               cli/ListingsCliTest.cpp cli/ConfigCliTest.cpp)
add_dependencies(test_app_cli qnav-cli)
# The session files' long sizes (runs of about 6.5 x 10^6 and 1.3 x 10^7 decisions saved and
# replayed): opt-in, `ctest -L slow`, some minutes each; skipped in the default suite.
add_test(NAME test_app_cli_long_sessions
         COMMAND test_app_cli --gtest_filter=SessionCliTest.LongRuns*)
set_tests_properties(test_app_cli_long_sessions PROPERTIES LABELS slow TIMEOUT 7200
                     ENVIRONMENT "QNAV_SLOW_TESTS=1;${QNAV_TEST_HOME_ENVIRONMENT}")
# Opt-in: QNAV_MAZEFILES_DIR names a folder of real micromouse text mazes; skipped without it.
# A collection of some hundreds of mazes takes about a minute (two qnav-cli runs per file).
qnav_core_test(test_real_mazes cli/RealMazesTest.cpp LABELS real-mazes TIMEOUT 300)
add_dependencies(test_real_mazes qnav-cli)
if(QNAV_BUILD_GUI)
  target_compile_definitions(test_app_cli PRIVATE QNAV_FIGURE_COMMANDS=1)
  qnav_widget_test(test_app_gui_command_line SOURCES gui/GuiCommandLineTest.cpp LINKS Qt6::Gui)
  target_compile_definitions(test_app_gui_command_line PRIVATE QNAV_GUI_PATH="$<TARGET_FILE:qnav>")
  add_dependencies(test_app_gui_command_line qnav)
  # The window started as a user starts it, on an X server of its own (Xvfb) and driven with
  # xdotool: autosave, a killed process, the restore at the next start, the last maze again.
  qnav_widget_test(test_app_gui_interactive_start SOURCES gui/GuiInteractiveStartTest.cpp)
  target_compile_definitions(test_app_gui_interactive_start
                             PRIVATE QNAV_GUI_PATH="$<TARGET_FILE:qnav>")
  add_dependencies(test_app_gui_interactive_start qnav)
endif()
