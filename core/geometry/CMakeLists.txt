# Sources of core/geometry: target_sources(contourlab_core PRIVATE file.cpp ...)
