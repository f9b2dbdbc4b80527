contourlab_core_test(test_util
  test_json_doc.cpp
  test_params.cpp
)
