add_library(eulerlab_studies STATIC
  gnuplot.cpp
  frames.cpp
)
target_include_directories(eulerlab_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eulerlab_studies PRIVATE
  EULERLAB_REPORTS_DIR="${PROJECT_SOURCE_DIR}/reports"
  EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(eulerlab_studies PUBLIC eulerlab_sim PRIVATE eulerlab_flags)
