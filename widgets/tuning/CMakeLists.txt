# contourlab_tuning_ui: the Tuning dock (issue 13 item 6) -- Bode, Nyquist, margins,
# step and ramp responses of one axis, relay autotune and the optimiser, on the
# core's frequency analysis (core/frequency) and optimiser (core/tune). It uses the
# document, the plot wrappers and the number format of contourlab_widgets, which
# in turn creates the dock: a cycle of two static libraries, which CMake links
# by repeating them.
add_library(contourlab_tuning_ui STATIC
  loop_response.h loop_response.cpp
  curve_plot.h curve_plot.cpp
  loop_page.h loop_page.cpp
  autotune_page.h autotune_page.cpp
  variable_list.h variable_list.cpp optimise_page.h optimise_page.cpp
  tuning_dock.h tuning_dock.cpp)
set_target_properties(contourlab_tuning_ui PROPERTIES AUTOMOC ON)
target_include_directories(contourlab_tuning_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(contourlab_tuning_ui
  PUBLIC contourlab_core Qt6::Widgets
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::Concurrent contourlab_widgets)
contourlab_warnings(contourlab_tuning_ui)
