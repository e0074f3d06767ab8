# Fuzz targets of the files users feed QNav, one per reader (README "Fuzzing"). Each file
# Fuzz<Name>.cpp defines LLVMFuzzerTestOneInput. With QNAV_FUZZ (clang) they are libFuzzer
# programs for scripts/fuzz.sh; otherwise they get a plain main (FuzzRegressionMain.cpp). Either
# way a test runs each over its seed corpus (corpus/NAME), every input that once made it fail
# (regressions/NAME) and, for the maze readers, the bundled mazes: the regression runs in every
# build, in a few seconds.
#
# steps.csv has no target: nothing in QNav reads it back (only the tests replay it).
set(QNAV_FUZZ_TARGETS maze_json micromouse_text maz_binary aria_map config_json experiment_file
    qtable_csv qtable_json)
set(QNAV_FUZZ_SOURCES_maze_json FuzzMazeJson.cpp)
set(QNAV_FUZZ_SOURCES_micromouse_text FuzzMicromouseText.cpp FuzzImportedMaze.h)
set(QNAV_FUZZ_SOURCES_maz_binary FuzzMazBinary.cpp FuzzImportedMaze.h)
set(QNAV_FUZZ_SOURCES_aria_map FuzzAriaMap.cpp FuzzImportedMaze.h)
set(QNAV_FUZZ_SOURCES_config_json FuzzConfigJson.cpp)
set(QNAV_FUZZ_SOURCES_experiment_file FuzzExperimentFile.cpp)
set(QNAV_FUZZ_SOURCES_qtable_csv FuzzQTableCsv.cpp FuzzEncoders.h)
set(QNAV_FUZZ_SOURCES_qtable_json FuzzQTableJson.cpp FuzzEncoders.h)
# Inputs beyond a target's own corpus.
set(QNAV_FUZZ_EXTRA_INPUTS_maze_json ${QNAV_MAZE_DIR})

if(NOT QNAV_FUZZ)
  # The plain main, compiled once for all the targets.
  add_library(qnav_fuzz_regression_main OBJECT FuzzRegressionMain.cpp)
  target_include_directories(qnav_fuzz_regression_main PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(qnav_fuzz_regression_main PRIVATE qnav_warnings)
endif()
foreach(name IN LISTS QNAV_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${QNAV_FUZZ_SOURCES_${name}} FuzzCheck.h)
  target_link_libraries(fuzz_${name} PRIVATE qnav_formats qnav_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${QNAV_FUZZ_EXTRA_INPUTS_${name}})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  if(QNAV_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # -runs=0: run the inputs given, then stop (no fuzzing, nothing written).
    add_test(NAME fuzz_regression_${name} COMMAND fuzz_${name} -runs=0 ${inputs})
  else()
    target_link_libraries(fuzz_${name} PRIVATE qnav_fuzz_regression_main)
    add_test(NAME fuzz_regression_${name} COMMAND fuzz_${name} ${inputs})
  endif()
  set_tests_properties(fuzz_regression_${name} PROPERTIES TIMEOUT 120 LABELS fuzz
                        ENVIRONMENT "${QNAV_TEST_ENVIRONMENT}")
endforeach()
