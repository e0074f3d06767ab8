# The window: MainWindow assembles the panels, the session, the charts and the editor; the
# classroom menus, the figure export menu and presentation mode; and runGui, the qnav program
# (app/gui/main.cpp calls it). The icon lives here.
add_library(qnav_shell STATIC
  ${PROJECT_SOURCE_DIR}/resources/qnav.qrc
  ClassroomMenus.h ClassroomMenus.cpp
  ExperimentsMenu.h ExperimentsMenu.cpp
  ParameterSweepDialog.h ParameterSweepDialog.cpp
  FigureExportMenu.h FigureExportMenu.cpp
  PresentationMode.h PresentationMode.cpp
  MainWindow.h MainWindow.cpp
  GuiOptions.h GuiOptions.cpp
  GuiApp.h GuiApp.cpp
  Translations.h Translations.cpp
  Autosave.h Autosave.cpp
)
target_link_libraries(qnav_shell PUBLIC qnav_editor qnav_figures PRIVATE qnav_warnings)
target_compile_definitions(qnav_shell PRIVATE QNAV_VERSION="${PROJECT_VERSION}"
                           QNAV_APP_ID="${QNAV_APP_ID}")

# The GUI's translations (Qt's linguist tools): lrelease builds each resources/translations/*.ts
# into the program (":/i18n/qnav_LANG.qm"); `cmake --build build --target update_translations`
# runs lupdate over every GUI source and the core texts marked QNAV_TRANSLATABLE (an alias of
# QT_TRANSLATE_NOOP: core/common/Translatable.h) to bring the catalogues up to date. These are the
# steps of qt_add_translations, spelled out because English, the source language, needs only its
# plural forms ("1 warning", "2 warnings"): lupdate -pluralonly for qnav_en.ts.
file(GLOB_RECURSE qnav_gui_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
set(qnav_translatable_sources ${qnav_gui_sources}
    ${PROJECT_SOURCE_DIR}/core/config/ParamRegistry.cpp
    ${PROJECT_SOURCE_DIR}/core/config/Presets.cpp
    ${PROJECT_SOURCE_DIR}/core/config/Scenarios.cpp
    ${PROJECT_SOURCE_DIR}/core/maze/MazeValidator.cpp)
set(qnav_translations_dir ${PROJECT_SOURCE_DIR}/resources/translations)
set(qnav_lupdate_options -tr-function-alias QT_TRANSLATE_NOOP+=QNAV_TRANSLATABLE -locations none
    -no-obsolete)
qt_add_lupdate(qnav_shell TS_FILES ${qnav_translations_dir}/qnav_de.ts
               SOURCES ${qnav_translatable_sources} OPTIONS ${qnav_lupdate_options})
qt_add_lupdate(qnav_english_plurals TS_FILES ${qnav_translations_dir}/qnav_en.ts
               SOURCES ${qnav_translatable_sources} INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
               OPTIONS ${qnav_lupdate_options} -pluralonly)
qt_add_lrelease(qnav_shell
                TS_FILES ${qnav_translations_dir}/qnav_de.ts ${qnav_translations_dir}/qnav_en.ts
                QM_FILES_OUTPUT_VARIABLE qnav_qm_files)
qt_add_resources(qnav_shell qnav_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
                 FILES ${qnav_qm_files})
