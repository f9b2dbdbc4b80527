# Sources of core/io: target_sources(contourlab_core PRIVATE file.cpp ...)
