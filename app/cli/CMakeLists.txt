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
  cmd_bode.cpp
  cmd_autotune.cpp
  cmd_tune.cpp
  mpi_ranks.cpp
)
target_link_libraries(contourlab-cli PRIVATE contourlab_core contourlab_version)
contourlab_warnings(contourlab-cli)

# MPI (optional): `mpirun -np N contourlab-cli study|tune ...` shares the runs out
# over the ranks (app/cli/mpi_ranks.cpp, core/study/ranks.h).
option(CONTOURLAB_MPI "Spread study and tune runs over MPI ranks under mpirun (OpenMPI)" ON)
set(CONTOURLAB_CLI_MPI OFF CACHE INTERNAL "contourlab-cli is built with MPI")
if(CONTOURLAB_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    target_link_libraries(contourlab-cli PRIVATE MPI::MPI_C)
    # The C API only: OpenMPI's mpi.h pulls in the removed C++ bindings otherwise.
    target_compile_definitions(contourlab-cli PRIVATE CONTOURLAB_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
    set(CONTOURLAB_CLI_MPI ON CACHE INTERNAL "contourlab-cli is built with MPI")
    set(CONTOURLAB_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "mpirun for the MPI tests")
  endif()
endif()
install(TARGETS contourlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# ballbar.pdf: drawn by the QPainter-only report library (widgets/report) on an
# offscreen QGuiApplication, in a module the CLI loads only for that
# (contourlab_ballbar_pdf, widgets/report/CMakeLists.txt): the CLI itself does not
# link Qt. Without the GUI build the CLI writes ballbar.json only.
if(CONTOURLAB_BUILD_GUI)
  target_include_directories(contourlab-cli PRIVATE ${PROJECT_SOURCE_DIR}/widgets)
  target_link_libraries(contourlab-cli PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(contourlab-cli PRIVATE CONTOURLAB_HAVE_REPORT=1
    CONTOURLAB_MODULE_RELDIR="../${CMAKE_INSTALL_LIBDIR}/contourlab")
  add_dependencies(contourlab-cli contourlab_ballbar_pdf)
endif()
