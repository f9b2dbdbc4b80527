target_sources(contourlab_core PRIVATE
  error.cpp
  json_doc.cpp
)
