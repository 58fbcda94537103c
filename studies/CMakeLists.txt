add_library(eulerlab_studies STATIC
  gnuplot.cpp
  frames.cpp
  comparison.cpp
  budget.cpp
  report.cpp
  study.cpp
  progress.cpp
  registry.cpp
  thresholds.cpp
  regular_file.cpp
  summary_file.cpp
  junit.cpp
  stability.cpp
  cost.cpp
  cost_bounce.cpp
  tunnelling.cpp
  restitution.cpp
  restitution_energy.cpp
  restitution_split.cpp
  tune.cpp
  work_cost.cpp
  timestep_budget.cpp
  tuning.cpp
  bench.cpp
)
target_include_directories(eulerlab_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(eulerlab_studies PRIVATE
  EULERLAB_REPORTS_DIR="${PROJECT_SOURCE_DIR}/reports"
  EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(eulerlab_studies PUBLIC eulerlab_sim nlohmann_json::nlohmann_json PRIVATE eulerlab_flags tomlplusplus::tomlplusplus)
target_link_libraries(eulerlab_studies PUBLIC eulerlab_reference)
