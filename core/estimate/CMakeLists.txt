# Contour-error models (SPEC section 4): one file per model, one table.
contourlab_area(cl_estimate
  SOURCES
    registry.cpp
    trace_view.cpp
    tangent.cpp
    circle.cpp
    velocity.cpp
    vector_estimate.cpp
    knot_point.cpp
    parametric.cpp
  DEPS cl_geometry cl_util)

