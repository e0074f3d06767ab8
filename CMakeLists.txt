cmake_minimum_required(VERSION 3.25)
project(QNav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(QNAV_BUILD_GUI "Build the Qt GUI and widgets" ON)
option(QNAV_BUILD_TESTS "Build the tests" ON)
option(QNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Warnings for our own targets only (not for the imported libraries).
add_library(qnav_warnings INTERFACE)
target_compile_options(qnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where the bundled mazes live, for tests and for programs run from the build tree.
set(QNAV_MAZE_DIR ${CMAKE_SOURCE_DIR}/mazes)

add_subdirectory(core)
if(QNAV_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(QNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(QNAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
