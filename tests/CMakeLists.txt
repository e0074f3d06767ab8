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
# The same list with its separators escaped, for gtest_discover_tests' PROPERTIES.
string(REPLACE ";" "\\;" QNAV_TEST_ENVIRONMENT_ESCAPED "${QNAV_TEST_ENVIRONMENT}")

function(qnav_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qnav_experiments GTest::gtest GTest::gtest_main qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
    QNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${QNAV_TEST_ENVIRONMENT_ESCAPED}")
endfunction()

# Qt Test tests of the widgets, run on the offscreen platform (no display needed):
#   qnav_widget_test(NAME SOURCES file... [LINKS target...]), each linking the narrowest targets.
function(qnav_widget_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "" "SOURCES;LINKS")
  add_executable(${name} ${test_SOURCES} ${PROJECT_SOURCE_DIR}/tests/widgets/SettingsIsolation.cpp)
  target_link_libraries(${name} PRIVATE ${test_LINKS} Qt6::Test qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
                             QNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${QNAV_TEST_ENVIRONMENT}" TIMEOUT 300)
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(QNAV_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(fuzz)
