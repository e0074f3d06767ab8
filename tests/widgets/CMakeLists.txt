qnav_qttest_pch_carrier()
# One test executable per source file, in the folder of the class it tests, linking the narrowest
# target that has it.
qnav_widget_test(test_widgets_text_value_text SOURCES text/ValueTextTest.cpp
                 LINKS qnav_text Qt6::Widgets)
qnav_widget_test(test_widgets_charts_downsampler SOURCES charts/MinMaxDownsamplerTest.cpp
                 LINKS qnav_charts)
qnav_widget_test(test_widgets_charts_plot_layer SOURCES charts/PlotLineLayerTest.cpp
                 LINKS qnav_charts)
qnav_widget_test(test_widgets_charts_history_charts SOURCES charts/HistoryChartsTest.cpp
                 LINKS qnav_charts)
qnav_widget_test(test_widgets_charts_history_series SOURCES charts/HistorySeriesTest.cpp
                 LINKS qnav_charts qnav_session)
qnav_widget_test(test_widgets_figures_reproduce SOURCES figures/ReproduceFiguresTest.cpp
                 LINKS qnav_figures)
qnav_widget_test(test_widgets_figures_export SOURCES figures/FigureExportTest.cpp
                 LINKS qnav_figures qnav_session)
qnav_widget_test(test_widgets_panels_models SOURCES panels/ActionValueTableModelTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_panels_rewards SOURCES panels/RewardTableModelTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_panels_reward_tables SOURCES panels/RewardTablesPanelTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_panels_parameters SOURCES panels/ParametersPanelTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_panels_charts SOURCES panels/ChartsPanelTest.cpp LINKS qnav_panels)
qnav_widget_test(test_widgets_panels_decision_text SOURCES panels/DecisionTextTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_scene_policy_overlay SOURCES scene/PolicyOverlayTest.cpp
                 LINKS qnav_scene)
qnav_widget_test(test_widgets_panels_scenario SOURCES panels/ScenarioPanelTest.cpp
                 LINKS qnav_panels)
qnav_widget_test(test_widgets_session_controller SOURCES session/SimulationControllerTest.cpp
                 LINKS qnav_session)
qnav_widget_test(test_widgets_session_timeline SOURCES session/RunTimelineTest.cpp
                 LINKS qnav_session)
qnav_widget_test(test_widgets_session_files SOURCES session/SessionFilesTest.cpp
                 LINKS qnav_session)
add_dependencies(test_widgets_session_files qnav-cli)
qnav_widget_test(test_widgets_session_settings_isolation SOURCES session/SettingsIsolationTest.cpp
                 LINKS qnav_session)
target_compile_definitions(test_widgets_session_settings_isolation
                           PRIVATE QNAV_TEST_HOME="${QNAV_TEST_HOME}")
qnav_widget_test(test_widgets_session_parameter_editing SOURCES session/ParameterEditingTest.cpp
                 LINKS qnav_session)
# The editor in QNav's window (the snapshot script takes the editor screenshots with this one).
qnav_widget_test(test_widgets_editor SOURCES editor/MazeEditorTest.cpp LINKS qnav_shell)
qnav_widget_test(test_widgets_editor_hooks SOURCES editor/MazeEditorHooksTest.cpp
                 LINKS qnav_editor)
qnav_widget_test(test_widgets_editor_document_undo SOURCES editor/MazeDocumentUndoTest.cpp
                 LINKS qnav_editor)
qnav_widget_test(test_widgets_shell_main_window SOURCES shell/MainWindowTest.cpp LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_learner_views SOURCES shell/LearnerViewsTest.cpp LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_classroom_menus SOURCES shell/ClassroomMenusTest.cpp
                 LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_parameter_sweep SOURCES shell/ParameterSweepDialogTest.cpp
                 LINKS qnav_shell)
add_dependencies(test_widgets_shell_parameter_sweep qnav-cli)
qnav_widget_test(test_widgets_shell_presentation_mode SOURCES shell/PresentationModeTest.cpp
                 LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_classroom_window SOURCES shell/ClassroomWindowTest.cpp
                 LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_experiment_session SOURCES shell/ExperimentSessionTest.cpp
                 LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_crash_restore SOURCES shell/CrashRestoreTest.cpp
                 LINKS qnav_shell)
# Opt-in (`ctest -L slow`): a run of about 10^7 steps reopened and crash-restored in the window.
qnav_widget_test(test_widgets_shell_long_session SOURCES shell/LongSessionTest.cpp
                 LINKS qnav_shell TIMEOUT 3600)
set_tests_properties(test_widgets_shell_long_session PROPERTIES LABELS slow)
add_dependencies(test_widgets_shell_long_session qnav-cli)
# Opt-in (`ctest -L slow -R soak`): an hour at the fastest speed (QNAV_SOAK_MINUTES), memory
# sampled, then a scrub to the first minute's steps, let go by the full store and made again.
qnav_widget_test(test_widgets_shell_soak SOURCES shell/SoakTest.cpp LINKS qnav_shell
                 TIMEOUT 7200)
set_tests_properties(test_widgets_shell_soak PROPERTIES LABELS slow)
# The window on a screen of each size: one program, run once per screen by the offscreen platform
# given that screen (tests/data/screens).
qnav_widget_test(test_widgets_shell_screen_fit SOURCES shell/ScreenFitTest.cpp LINKS qnav_shell
                 NO_TEST)
foreach(screen 1024x768 1366x768 1600x900 1920x1080)
  add_test(NAME test_widgets_shell_screen_fit_${screen} COMMAND test_widgets_shell_screen_fit)
  # Each screen's run with a home of its own, as every widget test (tests/CMakeLists.txt).
  file(MAKE_DIRECTORY ${QNAV_TEST_HOME}/screen_fit_${screen})
  string(REPLACE "${QNAV_TEST_HOME}" "${QNAV_TEST_HOME}/screen_fit_${screen}" screen_environment
         "${QNAV_WIDGET_TEST_ENVIRONMENT}")
  set_tests_properties(test_widgets_shell_screen_fit_${screen} PROPERTIES TIMEOUT 60 ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen:configfile=${QNAV_TEST_DATA_DIR}/screens/${screen}.json;QTEST_FUNCTION_TIMEOUT=55000;${screen_environment}")
endforeach()
qnav_widget_test(test_widgets_shell_translation SOURCES shell/TranslationTest.cpp LINKS qnav_shell)
target_compile_definitions(test_widgets_shell_translation PRIVATE
                           QNAV_TRANSLATIONS_DIR="${PROJECT_SOURCE_DIR}/resources/translations")
# The modal-dialog watchdog: a program whose test functions open dialogs nobody closes, run by
# test_widgets_support_watchdog, which sees each fail within seconds with the dialog's text.
qnav_widget_test(test_widgets_support_watchdog_provoked SOURCES support/WatchdogProvokedTest.cpp
                 LINKS Qt6::Widgets NO_TEST)
qnav_widget_test(test_widgets_support_watchdog SOURCES support/ModalDialogWatchdogTest.cpp
                 LINKS Qt6::Widgets)
target_compile_definitions(test_widgets_support_watchdog PRIVATE
  QNAV_PROVOKED_PATH="$<TARGET_FILE:test_widgets_support_watchdog_provoked>")
add_dependencies(test_widgets_support_watchdog test_widgets_support_watchdog_provoked)
qnav_widget_test(test_widgets_shell_unsaved_run SOURCES shell/UnsavedRunTest.cpp LINKS qnav_shell)
# The window at the entry points a user presses: File > Save view as image, the keyboard shortcuts,
# and the live run's drawing and reward-table edits.
qnav_widget_test(test_widgets_shell_figure_export_menu SOURCES shell/FigureExportMenuTest.cpp
                 LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_shortcuts SOURCES shell/ShortcutsTest.cpp LINKS qnav_shell)
qnav_widget_test(test_widgets_shell_live_run SOURCES shell/LiveRunTest.cpp LINKS qnav_shell)
