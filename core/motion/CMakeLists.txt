# Sources of core/motion: target_sources(contourlab_core PRIVATE file.cpp ...)
