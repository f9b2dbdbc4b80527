# Toolpath import: the RS-274/NGC interpreter (LinuxCNC dialect), DXF (dxflib)
# and CSV readers, and the scenario path types "gcode", "dxf" and "csv".
contourlab_area(cl_gcode
  SOURCES
    block.cpp
    chain.cpp
    codes.cpp
    csv_reader.cpp
    cycles.cpp
    dxf_check.cpp
    dxf_reader.cpp
    execute.cpp
    expr.cpp
    interp.cpp
    interp_params.cpp
    motion.cpp
    path_build.cpp
    path_import.cpp
    program.cpp
    segments_json.cpp
    source.cpp
    spline_math.cpp
    summary.cpp
  DEPS cl_geometry cl_util
  PRIVATE_DEPS PkgConfig::DXFLIB)
