# Sources of core/cutting: target_sources(contourlab_core PRIVATE file.cpp ...)
