# Tests mirror the source folders: one GoogleTest executable per core folder, Qt Test for widgets.
include(GoogleTest)

function(qnav_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qnav_sim GTest::gtest GTest::gtest_main qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
    QNAV_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(core)
if(QNAV_BUILD_GUI)
  add_subdirectory(widgets)
endif()
