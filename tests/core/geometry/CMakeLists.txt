contourlab_core_test(test_geometry
  SOURCES
    geo_test_util.cpp test_nearest.cpp test_tracking.cpp test_length_derivs.cpp
    test_nurbs_circle.cpp test_path_json.cpp test_pieces.cpp
  LIBS cl_geometry)
