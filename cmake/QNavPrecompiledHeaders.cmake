# Precompiled headers. Most of a clean build's time went into parsing the same heavy headers in
# every source file: the C++ library, nlohmann-json and Eigen in the core; Qt Widgets and Charts
# in the widgets; GoogleTest or Qt Test in the tests (a widget test spent 9.5 of its 13.5 s in
# the parser). Each kind of target has one carrier target that compiles its headers once, and
# every target of that kind reuses the carrier's header (REUSE_FROM) instead of compiling its own,
# which would cost as much as it saves for the one- or two-file test programs. GCC uses a
# precompiled header only when the flags it was made with match (the position-independent code
# Qt asks for, above all), so the carriers are made with the flags of the targets that reuse them.
#
# Off (-DQNAV_PRECOMPILED_HEADERS=OFF) every source parses its headers itself, as before: the
# headers force-included here are ones those sources include anyway, or harmless extras.


set(QNAV_PCH_CORE_HEADERS <algorithm> <array> <cmath> <cstdint> <functional> <map> <memory>
    <optional> <span> <string> <string_view> <vector> <nlohmann/json.hpp> <Eigen/Core>)

set(QNAV_PCH_QT_HEADERS <QObject> <QString> <QStringList> <QTimer> <QElapsedTimer> <QDir> <QFile>
    <QFileInfo> <QLocale> <QSettings> <QPointer> <QTemporaryDir> <QCoreApplication> <QApplication>
    <QWidget> <QMainWindow> <QDockWidget> <QLabel> <QPushButton> <QComboBox> <QLineEdit>
    <QDoubleSpinBox> <QSpinBox> <QCheckBox> <QVBoxLayout> <QHBoxLayout> <QFormLayout>
    <QMessageBox> <QFileDialog> <QMenu> <QMenuBar> <QAction> <QStatusBar> <QTableView>
    <QGraphicsScene> <QGraphicsView> <QPainter> <QPen> <QImage>)

# qnav_pch_carrier(NAME HEADERS... LINKS...): an object library of one empty source whose only job
# is to compile HEADERS with the flags LINKS bring.
function(qnav_pch_carrier name)
  cmake_parse_arguments(PARSE_ARGV 1 carrier "" "" "HEADERS;LINKS")
  set(source ${CMAKE_BINARY_DIR}/pch/${name}.cpp)
  file(WRITE ${source}.in "// Compiles the precompiled header of ${name}; no code of its own.\n")
  configure_file(${source}.in ${source} COPYONLY)
  add_library(${name} OBJECT ${source})
  # qnav_warnings too: -Wpedantic changes what the compiler predefines (__cpp_runtime_arrays).
  target_link_libraries(${name} PRIVATE ${carrier_LINKS} qnav_warnings)
  target_precompile_headers(${name} PRIVATE ${carrier_HEADERS})
  set_target_properties(${name} PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF)
endfunction()

# qnav_reuse_pch(CARRIER TARGET...): TARGETs parse CARRIER's precompiled header.
# The widget tests' carrier: <QtTest> brings the whole of QtCore's and QtTest's headers into each
# test's file (2.4 s of 4 here). Qt's test module defines QT_TESTCASE_SOURCEDIR and _BUILDDIR as
# the target's own folders, and GCC takes a precompiled header only where they are the same: so
# the carrier is made in the folder of the tests that use it (tests/widgets), by a call there.
function(qnav_qttest_pch_carrier)
  if(QNAV_PRECOMPILED_HEADERS AND QNAV_BUILD_GUI)
    qnav_pch_carrier(qnav_pch_qttest HEADERS ${QNAV_PCH_CORE_HEADERS} ${QNAV_PCH_QT_HEADERS}
                     <QtTest> <QSignalSpy> LINKS nlohmann_json::nlohmann_json Eigen3::Eigen
                     Qt6::Widgets Qt6::Test)
  endif()
endfunction()

function(qnav_reuse_pch carrier)
  foreach(target IN LISTS ARGN)
    target_precompile_headers(${target} REUSE_FROM ${carrier})
  endforeach()
endfunction()

# The C++ targets defined in DIR and below it (libraries and programs, not interface targets).
function(qnav_targets_under dir out)
  set(found)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$"
       AND NOT target MATCHES "^qnav_pch_")
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    qnav_targets_under(${subdir} below)
    list(APPEND found ${below})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# How TARGET links Qt: "usage" when Qt's headers, definitions and -fPIC reach its sources (a
# library it links, or one of theirs, links Qt publicly), "link" when Qt only comes to its link
# line (a static library's private dependency), empty when it does not link Qt at all.
function(qnav_qt_reach target out)
  set(pending ${target})
  set(seen)
  set(result "")
  while(pending)
    list(POP_FRONT pending entry)
    string(REGEX MATCH "^(usage|link):(.*)$" parsed "${entry}")
    if(parsed)
      set(reach ${CMAKE_MATCH_1})
      set(current ${CMAKE_MATCH_2})
    else()
      set(reach usage)
      set(current ${entry})
    endif()
    if("${reach}:${current}" IN_LIST seen OR NOT TARGET ${current})
      continue()
    endif()
    list(APPEND seen "${reach}:${current}")
    if(current MATCHES "^Qt6::")
      if(reach STREQUAL "usage")
        set(result usage)
        break()
      endif()
      set(result link)
      continue()
    endif()
    set(links)
    if(current STREQUAL target)
      get_target_property(links ${current} LINK_LIBRARIES)
    else()
      get_target_property(links ${current} INTERFACE_LINK_LIBRARIES)
    endif()
    if(NOT links)
      continue()
    endif()
    foreach(link IN LISTS links)
      if(link MATCHES "^\\$<LINK_ONLY:(.*)>$")
        list(APPEND pending "link:${CMAKE_MATCH_1}")
      else()
        list(APPEND pending "${reach}:${link}")
      endif()
    endforeach()
  endwhile()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

# With QNAV_UNITY_BUILD, a library's files are compiled six at a time in one unit: each unit
# loads the precompiled header and instantiates the shared templates (nlohmann-json, Eigen) once.
# The tests stay one file a unit: their helpers share names from file to file.
function(qnav_unity_library target)
  get_target_property(type ${target} TYPE)
  if(QNAV_UNITY_BUILD AND type MATCHES "LIBRARY$")
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  endif()
endfunction()

# Every C++ target of the project takes the carrier of its kind: core code (no Qt), GoogleTest
# programs, Qt code (the widget tests included: their Qt Test stays out of the header, as its
# definitions differ from folder to folder), GoogleTest programs that link Qt.
function(qnav_use_precompiled_headers)
  if(NOT QNAV_PRECOMPILED_HEADERS)
    qnav_targets_under(${PROJECT_SOURCE_DIR} targets)
    foreach(target IN LISTS targets)
      qnav_unity_library(${target})
    endforeach()
    return()
  endif()
  set(core LINKS nlohmann_json::nlohmann_json Eigen3::Eigen)
  qnav_pch_carrier(qnav_pch_core HEADERS ${QNAV_PCH_CORE_HEADERS} ${core})
  if(QNAV_BUILD_TESTS)
    qnav_pch_carrier(qnav_pch_gtest HEADERS ${QNAV_PCH_CORE_HEADERS} <gtest/gtest.h> ${core}
                     GTest::gtest)
  endif()
  if(QNAV_BUILD_GUI)
    # Qt Widgets' most used classes, not its umbrella header: with debug info a precompiled
    # header costs time to load too (the umbrella's 398 MB take 2 s a file), and the Charts,
    # Svg and Test modules would need their definitions (QT_CHARTS_LIB...) in every target.
    qnav_pch_carrier(qnav_pch_qt HEADERS ${QNAV_PCH_CORE_HEADERS} ${QNAV_PCH_QT_HEADERS} ${core}
                     Qt6::Widgets)
  endif()
  qnav_targets_under(${PROJECT_SOURCE_DIR} targets)
  foreach(target IN LISTS targets)
    get_target_property(links ${target} LINK_LIBRARIES)
    qnav_qt_reach(${target} qt)
    set(gtest FALSE)
    if(links MATCHES "GTest::gtest")
      set(gtest TRUE)
    endif()
    # Qt's definitions and -fPIC reach a target's sources only through usage requirements: a
    # program Qt comes to only at the link (qnav-cli, test_app_cli) compiles as plain core code.
    set(qttest FALSE)
    if(TARGET qnav_pch_qttest AND links MATCHES "Qt6::Test")
      get_target_property(test_folder qnav_pch_qttest SOURCE_DIR)
      get_target_property(target_folder ${target} SOURCE_DIR)
      if(test_folder STREQUAL target_folder)
        set(qttest TRUE)
      endif()
    endif()
    if(qt STREQUAL "usage" AND qttest)
      set(carrier qnav_pch_qttest)
    elseif(qt STREQUAL "usage")
      set(carrier qnav_pch_qt)
    elseif(gtest)
      set(carrier qnav_pch_gtest)
    else()
      set(carrier qnav_pch_core)
    endif()
    qnav_reuse_pch(${carrier} ${target})
    qnav_unity_library(${target})
    get_target_property(type ${target} TYPE)
    if(qt STREQUAL "usage" AND type STREQUAL "EXECUTABLE")
      # A test's moc output is included by its own file, so the file automoc makes for the
      # program is all but empty: loading the Qt header (1.6 s) would be its whole cost.
      get_target_property(binary_dir ${target} BINARY_DIR)
      set_source_files_properties(${binary_dir}/${target}_autogen/mocs_compilation.cpp
                                  TARGET_DIRECTORY ${target}
                                  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
    if(NOT qt STREQUAL "usage")
      # CMAKE_AUTOMOC is on for the whole GUI build; code that cannot include Qt has nothing for
      # moc, and its automoc step only costs build time.
      set_target_properties(${target} PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF)
    endif()
  endforeach()
endfunction()
