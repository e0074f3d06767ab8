# Tests mirror the source folders: one GoogleTest executable per core folder, Qt Test for widgets.
include(GoogleTest)

# Every test runs with a HOME and XDG folders of its own in the build tree, so that nothing the
# suite runs (QSettings, a child qnav, a standard location) reads or writes the user's real
# ~/.config, ~/.local or ~/.cache. The widget tests also switch on Qt's standard-paths test mode
# (widgets/SettingsIsolation.cpp).
set(QNAV_TEST_HOME ${CMAKE_BINARY_DIR}/test-home)
file(MAKE_DIRECTORY ${QNAV_TEST_HOME})
set(QNAV_TEST_ENVIRONMENT HOME=${QNAV_TEST_HOME} XDG_CONFIG_HOME=${QNAV_TEST_HOME}/.config
    XDG_DATA_HOME=${QNAV_TEST_HOME}/.local/share XDG_CACHE_HOME=${QNAV_TEST_HOME}/.cache
    XDG_STATE_HOME=${QNAV_TEST_HOME}/.local/state)
# GoogleTest's discovery (CMake 3.25) splits a list-valued property into separate arguments of
# set_tests_properties, so the core and CLI tests get HOME alone: they read no Qt settings or
# standard locations, and every XDG default lies under HOME.
set(QNAV_TEST_HOME_ENVIRONMENT HOME=${QNAV_TEST_HOME})

# The fixtures the tests read: all inside the repository (tests/data/README.md says what each is).
set(QNAV_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)

# GoogleTest tests of the core and the CLI, one CTest test per test case:
#   qnav_core_test(NAME source... [LABELS label...] [TIMEOUT seconds]).
# Every test case gets a time limit well under the suite's (scripts/test.sh), 60 s unless told.
function(qnav_core_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "TIMEOUT" "LABELS")
  if(NOT test_TIMEOUT)
    set(test_TIMEOUT 60)
  endif()
  add_executable(${name} ${test_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE qnav_experiments GTest::gtest GTest::gtest_main qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
    QNAV_TEST_DATA_DIR="${QNAV_TEST_DATA_DIR}"
    QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  if(NOT test_LABELS)
    set(test_LABELS core)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${test_TIMEOUT}
                       LABELS "${test_LABELS}" ENVIRONMENT "${QNAV_TEST_HOME_ENVIRONMENT}")
endfunction()

# Qt Test tests of the widgets, run on the offscreen platform (no display needed):
#   qnav_widget_test(NAME SOURCES file... [LINKS target...] [TIMEOUT seconds] [NO_TEST]), each
# linking the narrowest targets. Each has the modal-dialog watchdog (tests/widgets/support): a
# dialog it did not expect fails it within seconds with the dialog's text. Qt Test's own watchdog
# (QTEST_FUNCTION_TIMEOUT) stops one test function that hangs otherwise, naming it, before CTest's
# limit for the whole program (60 s unless told). NO_TEST builds a program another test runs.
if(QNAV_BUILD_GUI)
  # Compiled once for every widget test: the modal-dialog watchdog and the settings isolation.
  add_library(qnav_test_modal_watchdog OBJECT widgets/support/ModalDialogWatchdog.cpp
                                              widgets/support/ModalDialogWatchdog.h
                                              widgets/SettingsIsolation.cpp)
  target_link_libraries(qnav_test_modal_watchdog PUBLIC Qt6::Widgets Qt6::Test)
  target_include_directories(qnav_test_modal_watchdog PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(qnav_test_modal_watchdog PRIVATE qnav_warnings)
endif()
# The widget tests' environment besides their platform: their HOME and, under TSan, the
# suppressions of Qt's own thread joins, which TSan cannot see in Debian's uninstrumented Qt
# (tests/sanitizers/tsan-qt.supp says which and why).
set(QNAV_WIDGET_TEST_ENVIRONMENT ${QNAV_TEST_ENVIRONMENT})
if(QNAV_SANITIZE MATCHES "thread")
  list(APPEND QNAV_WIDGET_TEST_ENVIRONMENT
       "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan-qt.supp")
endif()
function(qnav_widget_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "NO_TEST" "TIMEOUT" "SOURCES;LINKS")
  if(NOT test_TIMEOUT)
    set(test_TIMEOUT 60)
  endif()
  add_executable(${name} ${test_SOURCES})
  target_link_libraries(${name} PRIVATE ${test_LINKS} qnav_test_modal_watchdog Qt6::Test
                        qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
                             QNAV_TEST_DATA_DIR="${QNAV_TEST_DATA_DIR}"
                             QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  if(test_NO_TEST)
    return()
  endif()
  add_test(NAME ${name} COMMAND ${name})
  math(EXPR function_timeout_ms "(${test_TIMEOUT} - 5) * 1000")
  # A home of its own: widget tests run in parallel and save settings (a window that closes
  # writes its layout and speed), so a shared settings file would let one test read another's.
  file(MAKE_DIRECTORY ${QNAV_TEST_HOME}/${name})
  string(REPLACE "${QNAV_TEST_HOME}" "${QNAV_TEST_HOME}/${name}" test_environment
         "${QNAV_WIDGET_TEST_ENVIRONMENT}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${test_TIMEOUT} ENVIRONMENT
                       "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=${function_timeout_ms};${test_environment}")
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(QNAV_BUILD_GUI)
  add_subdirectory(widgets)
endif()

# The install rules, tried as a package would use them (tests/install/staged-install-test.sh).
if(QNAV_BUILD_GUI)
  add_test(NAME install_staged
           COMMAND ${PROJECT_SOURCE_DIR}/tests/install/staged-install-test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(install_staged PROPERTIES TIMEOUT 120 LABELS install)
endif()

# The scripts in scripts/ as a user runs them.
add_test(NAME test_scripts_sweep_parallel
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/SweepParallelTest.sh
                 $<TARGET_FILE:qnav-cli> ${QNAV_MAZE_DIR})
set_tests_properties(test_scripts_sweep_parallel PROPERTIES TIMEOUT 120)

add_subdirectory(fuzz)
