contourlab_area(cl_geometry
  SOURCES
    curve.cpp numeric.cpp box_tree.cpp
    line.cpp arc.cpp spiral.cpp parabola.cpp involute.cpp
    bezier_piece.cpp spline_curve.cpp spline.cpp
    polyline.cpp composite.cpp
    path_json.cpp path_descs.cpp
  DEPS cl_util Eigen3::Eigen)
