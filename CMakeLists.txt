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
# The heavy headers parsed once per kind of target (cmake/QNavPrecompiledHeaders.cmake); with
# -Winvalid-pch, a header a target cannot use is a warning rather than a silent full parse.
option(QNAV_PRECOMPILED_HEADERS "Precompile the heavy headers once per kind of target" ON)
# The libraries' sources compiled a few at a time in one unit (cmake/QNavPrecompiledHeaders.cmake).
option(QNAV_UNITY_BUILD "Compile the libraries as unity builds" ON)
# Sanitizers for every target, as -fsanitize takes them: "address,undefined" or "thread"
# (scripts/build.sh --sanitize LIST builds with them in a folder of its own).
set(QNAV_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread")
# The fuzz targets of tests/fuzz with libFuzzer (clang only; scripts/fuzz.sh). Off: they are built
# with a plain main that runs them over their corpus, as a test.
option(QNAV_FUZZ "Build the fuzz targets with libFuzzer (needs clang's -fsanitize=fuzzer)" OFF)

# LLVM's linker where it is installed (scripts/deps.sh installs it): it links a widget test
# program in 0.8 s where GNU ld takes 4.1 s, and a build links some sixty programs.
option(QNAV_USE_LLD "Link with lld when the compiler can" ON)
if(QNAV_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld QNAV_HAVE_LLD)
  if(QNAV_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

if(QNAV_SANITIZE)
  # Every report stops the program, so that a test with one fails; frame pointers for readable
  # stacks.
  add_compile_options(-fsanitize=${QNAV_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${QNAV_SANITIZE})
  if(QNAV_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(QNAV_FUZZ)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_cxx_source_compiles([[
    #include <cstddef>
    #include <cstdint>
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
  ]] QNAV_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT QNAV_HAVE_LIBFUZZER)
    message(FATAL_ERROR "QNAV_FUZZ needs a compiler with -fsanitize=fuzzer: clang with "
                        "libclang-rt-dev (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Coverage feedback from all of QNav's code, not only from the targets' own files.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for our own targets only (not for the imported libraries).
add_library(qnav_warnings INTERFACE)
target_compile_options(qnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${QNAV_PRECOMPILED_HEADERS}>:-Winvalid-pch>)
# Through a precompiled header GCC 12 no longer treats the C++ library's inlined std::string
# copies as system code and reports its known false "array bounds" and "string overflow"
# warnings in them, in every file that joins two strings; our own code keeps these warnings in
# a build without precompiled headers.
if(QNAV_PRECOMPILED_HEADERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(qnav_warnings INTERFACE -Wno-array-bounds -Wno-stringop-overflow
                         -Wno-stringop-overread)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Where the bundled mazes live, for tests and for programs run from the build tree.
set(QNAV_MAZE_DIR ${CMAKE_SOURCE_DIR}/mazes)

# What names the installed application (resources/CMakeLists.txt, the package, the window).
# The reverse-DNS id of the menu entry, its icon and the AppStream component (resources/ holds
# the desktop file under that name).
set(QNAV_APP_ID "io.github.qnav.QNav")
set(QNAV_HOMEPAGE_URL "https://github.com/qnav/qnav" CACHE STRING "QNav's home page")
set(QNAV_SCREENSHOT_URL
    "https://raw.githubusercontent.com/qnav/qnav/main/docs/screenshot-spiral-200-steps.png"
    CACHE STRING "The screenshot the AppStream metadata shows")
set(QNAV_MAINTAINER "QNav maintainers <qnav@example.org>" CACHE STRING
    "Maintainer of the Debian package")
set(QNAV_PACKAGE_RELEASE 1 CACHE STRING "Debian revision of the package")
# The date of this version's release (AppStream and the Debian changelog want one).
set(QNAV_RELEASE_DATE "2026-12-16")
set(QNAV_RELEASE_DATE_RFC2822 "Wed, 16 Dec 2026 12:00:00 +0000")

# Its functions come first: the widget tests' folder makes a carrier of its own (QtTest's
# definitions name the folder).
include(cmake/QNavPrecompiledHeaders.cmake)

add_subdirectory(core)
if(QNAV_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Svg Test LinguistTools)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)
include(cmake/QNavPackaging.cmake)

if(QNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(QNAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

qnav_use_precompiled_headers()
