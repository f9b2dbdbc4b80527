# Sources of core/control: target_sources(contourlab_core PRIVATE file.cpp ...)
