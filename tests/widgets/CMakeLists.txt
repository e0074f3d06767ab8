# Qt Test tests of the widgets, run on the offscreen platform (no display needed).
function(qnav_widget_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE qnav_widgets Qt6::Test qnav_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE QNAV_MAZE_DIR="${QNAV_MAZE_DIR}"
                             QNAV_CLI_PATH="$<TARGET_FILE:qnav-cli>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

qnav_widget_test(test_widgets_models QTableModelTest.cpp)
qnav_widget_test(test_widgets_rewards RewardTableModelTest.cpp)
qnav_widget_test(test_widgets_controller SimulationControllerTest.cpp)
qnav_widget_test(test_widgets_downsampler MinMaxDownsamplerTest.cpp)
qnav_widget_test(test_widgets_export ExportTest.cpp)
qnav_widget_test(test_widgets_panels PanelsTest.cpp)
add_dependencies(test_widgets_export qnav-cli)
qnav_widget_test(test_widgets_reproduce ReproduceFiguresTest.cpp)
