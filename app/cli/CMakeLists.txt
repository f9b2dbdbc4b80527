# contourlab-cli: the engine headless (contract: SPEC section 9, docs/cli.md).
add_executable(contourlab-cli
  main.cpp
  cli_util.cpp
  cmd_run.cpp
  cmd_study.cpp
  cmd_gcode.cpp
  cmd_cutting.cpp
  cmd_analyse.cpp cmd_identify.cpp cmd_export.cpp
  cmd_ballbar.cpp
)
target_link_libraries(contourlab-cli PRIVATE contourlab_core)
contourlab_warnings(contourlab-cli)
install(TARGETS contourlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# ballbar.pdf: drawn by the QPainter-only report library (widgets/report) on an
# offscreen QGuiApplication; without the GUI build the CLI writes ballbar.json only.
if(CONTOURLAB_BUILD_GUI)
  target_link_libraries(contourlab-cli PRIVATE contourlab_report)
  target_compile_definitions(contourlab-cli PRIVATE CONTOURLAB_HAVE_REPORT=1)
endif()
