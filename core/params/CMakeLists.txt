target_sources(contourlab_core PRIVATE
  param.cpp
)
