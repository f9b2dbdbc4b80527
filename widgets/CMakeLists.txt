# contourlab_widgets: Qt panels and views (depends on the core). The GUI helper
# owns this file; the 3-D view lives in view3d/ as its own library
# (contourlab_view3d) so that VTK is compiled in one place only.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets PrintSupport Concurrent Svg Test)
find_package(QCustomPlotQt6 REQUIRED)

if(CONTOURLAB_BUILD_VTK)
  add_subdirectory(view3d)
endif()
add_subdirectory(help)  # the user guide window, the docks' "?", About (release helper)
add_subdirectory(report)
add_subdirectory(tuning)  # the Tuning dock (contourlab_tuning_ui)

add_library(contourlab_widgets STATIC
  runner/run_types.h runner/mailbox.h runner/mailbox.cpp
  runner/sim_worker.h runner/sim_worker.cpp runner/sim_runner.h runner/sim_runner.cpp
  runner/validate.h runner/validate.cpp
  util/atomic_save.h util/atomic_save.cpp util/autosave.h util/autosave.cpp
  util/undo_keys.h util/undo_keys.cpp util/number_format.h util/number_format.cpp
  util/field_error.h util/field_error.cpp util/help_text.h util/help_text.cpp
  document/targets.h document/targets.cpp
  document/scenario_document.h document/scenario_document.cpp
  document/edit_command.h document/edit_command.cpp
  document/rebase.h document/rebase.cpp
  draw/draw_model.h draw/draw_model.cpp draw/draw_tool.h draw/draw_tool.cpp
  draw/add_point_command.h draw/add_point_command.cpp
  draw/move_point_command.h draw/move_point_command.cpp
  draw/delete_point_command.h draw/delete_point_command.cpp
  panels/slider_spin.h panels/slider_spin.cpp panels/param_form.h panels/param_form.cpp
  panels/model_picker.h panels/model_picker.cpp panels/binding.h panels/binding.cpp
  panels/path_panel.h panels/path_panel.cpp panels/machine_panel.h panels/machine_panel.cpp
  panels/control_panel.h panels/control_panel.cpp panels/results_panel.h panels/results_panel.cpp
  panels/cutting_panel.h panels/cutting_panel.cpp panels/points_editor.h panels/points_editor.cpp
  plots/plot_widget.h plots/plot_widget.cpp plots/thinning.h plots/thinning.cpp
  plots/palette.h plots/palette.cpp plots/ballbar.h
  plots/xy_plot.h plots/xy_plot.cpp plots/polar_plot.h plots/polar_plot.cpp
  plots/series_plot.h plots/series_plot.cpp plots/learning_plot.h plots/learning_plot.cpp
  export/result_export.h export/result_export.cpp
  export/image_export_dialog.h export/image_export_dialog.cpp
  export/report_pdf.h export/report_pdf.cpp
  compare/compare_study.h compare/compare_study.cpp compare/compare_dialog.h compare/compare_dialog.cpp
  window/central_views.h window/central_views.cpp
  window/main_window.h window/main_window.cpp window/main_window_files.cpp
  window/main_window_report.cpp window/scenario_title.h window/scenario_title.cpp
  window/presets.h window/presets.cpp window/session_store.h window/session_store.cpp
  window/run_status.h window/run_status.cpp window/screenshot.h window/screenshot.cpp
  window/app_setup.h window/app_setup.cpp
  capture/overlay.h capture/overlay.cpp capture/capture_load.h capture/capture_load.cpp
  capture/capture_session.h capture/capture_session.cpp
  capture/identify_dialog.h capture/identify_dialog.cpp capture/main_window_capture.cpp
  ${PROJECT_SOURCE_DIR}/resources/contourlab.qrc)
set_target_properties(contourlab_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(contourlab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(contourlab_widgets
  PUBLIC contourlab_core Qt6::Widgets
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport Qt6::Svg contourlab_report contourlab_tuning_ui)
target_compile_definitions(contourlab_widgets PRIVATE
  CONTOURLAB_VERSION="${PROJECT_VERSION}"
  CONTOURLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET contourlab_view3d)
  target_link_libraries(contourlab_widgets PRIVATE contourlab_view3d)
  target_compile_definitions(contourlab_widgets PRIVATE CONTOURLAB_HAVE_VTK=1)
endif()
target_link_libraries(contourlab_widgets PUBLIC contourlab_help)
contourlab_warnings(contourlab_widgets)
