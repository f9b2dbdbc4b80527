# Sources of core/gcode: target_sources(contourlab_core PRIVATE file.cpp ...)
