# Tests mirror the source folders: one GoogleTest executable per core folder, Qt Test for widgets.
include(GoogleTest)

function(qnav_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qnav_experiments GTest::gtest GTest::gtest_main qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
    QNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Qt Test tests of the widgets, run on the offscreen platform (no display needed):
#   qnav_widget_test(NAME SOURCES file... [LINKS target...]), each linking the narrowest targets.
function(qnav_widget_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "" "SOURCES;LINKS")
  add_executable(${name} ${test_SOURCES})
  target_link_libraries(${name} PRIVATE ${test_LINKS} Qt6::Test qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
                             QNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

add_subdirectory(core)
add_subdirectory(app)
if(QNAV_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(fuzz)
