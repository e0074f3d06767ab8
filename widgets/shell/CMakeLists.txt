# The window: MainWindow assembles the panels, the session, the charts and the editor; the
# classroom menus, the figure export menu and presentation mode; and runGui, the qnav program
# (app/gui/main.cpp calls it). The icon lives here.
add_library(qnav_shell STATIC
  ${PROJECT_SOURCE_DIR}/resources/qnav.qrc
  BundledMazes.h BundledMazes.cpp
  ClassroomMenus.h ClassroomMenus.cpp
  ExperimentsMenu.h ExperimentsMenu.cpp
  ParameterSweepDialog.h ParameterSweepDialog.cpp
  FigureExportMenu.h FigureExportMenu.cpp
  PresentationMode.h PresentationMode.cpp
  MainWindow.h MainWindow.cpp
  GuiApp.h GuiApp.cpp
  Translations.h Translations.cpp
)
target_link_libraries(qnav_shell PUBLIC qnav_editor qnav_figures PRIVATE qnav_warnings)
target_compile_definitions(qnav_shell PRIVATE QNAV_VERSION="${PROJECT_VERSION}"
                           QNAV_APP_ID="${QNAV_APP_ID}")

# The GUI's translations (Qt's linguist tools): lrelease builds each resources/translations/*.ts
# into the program (":/i18n/qnav_LANG.qm"); `cmake --build build --target update_translations`
# runs lupdate over every GUI source and the core texts marked QNAV_TRANSLATABLE (an alias of
# QT_TRANSLATE_NOOP: core/common/Translatable.h) to bring the catalogues up to date. qnav_en.ts
# holds only the English plural forms ("1 warning", "2 warnings").
file(GLOB_RECURSE qnav_gui_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
set(qnav_marked_core_sources
    ${PROJECT_SOURCE_DIR}/core/config/ParamRegistry.cpp
    ${PROJECT_SOURCE_DIR}/core/config/Presets.cpp
    ${PROJECT_SOURCE_DIR}/core/config/Scenarios.cpp
    ${PROJECT_SOURCE_DIR}/core/maze/MazeValidator.cpp)
qt_add_translations(qnav_shell
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/qnav_de.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/qnav_en.ts
  SOURCES ${qnav_gui_sources} ${qnav_marked_core_sources}
  LUPDATE_OPTIONS -tr-function-alias QT_TRANSLATE_NOOP+=QNAV_TRANSLATABLE -locations none
                  -no-obsolete
)
