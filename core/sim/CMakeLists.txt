# Sources of core/sim: target_sources(contourlab_core PRIVATE file.cpp ...)
