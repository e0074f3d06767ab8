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
)
target_link_libraries(qnav_shell PUBLIC qnav_editor qnav_figures PRIVATE qnav_warnings)
target_compile_definitions(qnav_shell PRIVATE QNAV_VERSION="${PROJECT_VERSION}"
                           QNAV_APP_ID="${QNAV_APP_ID}")
