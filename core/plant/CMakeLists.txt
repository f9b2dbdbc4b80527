# Sources of core/plant: target_sources(contourlab_core PRIVATE file.cpp ...)
