# Sources of core/estimate: target_sources(contourlab_core PRIVATE file.cpp ...)
