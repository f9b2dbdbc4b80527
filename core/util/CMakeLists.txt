contourlab_area(cl_util
  SOURCES error.cpp json_doc.cpp memory.cpp param.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
