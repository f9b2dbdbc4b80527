contourlab_core_test(test_util
  SOURCES test_json_doc.cpp test_params.cpp test_param_binding.cpp
  LIBS cl_util)
