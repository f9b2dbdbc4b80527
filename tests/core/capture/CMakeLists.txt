contourlab_core_test(test_capture
  SOURCES test_capture_reader.cpp test_analyse.cpp test_identify.cpp test_export.cpp)
