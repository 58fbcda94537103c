# The least-squares fits every study shares (observed order, error constant), on Eigen.
add_library(eulerlab_fit STATIC fit.cpp)
target_include_directories(eulerlab_fit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab_fit PRIVATE eulerlab_flags Eigen3::Eigen)

add_library(eulerlab_studies STATIC
  gnuplot.cpp
  frames.cpp
  comparison.cpp
  budget.cpp
  quantile.cpp
  horizon.cpp
  ks_test.cpp
  growth_rate.cpp
  perturbed_ensemble.cpp
  distributions.cpp
  report.cpp
  report_captions.cpp
  report_curation.cpp
  impact_speeds.cpp
  study.cpp
  sweep.cpp
  archive.cpp
  progress.cpp
  registry.cpp
  thresholds.cpp
  regular_file.cpp
  summary_file.cpp
  junit.cpp
  stability.cpp
  stability_smoke.cpp
  drag_fall_error.cpp
  cost.cpp
  cost_bounce.cpp
  cost_presets.cpp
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
target_link_libraries(eulerlab_studies PUBLIC eulerlab_reference eulerlab_fit)
