add_executable(eulerlab
  main.cpp
  cli_common.cpp
  output_files.cpp
  resource_check.cpp
  temp_cleanup.cpp
  run_command.cpp
  reference_command.cpp
  report_command.cpp
  study_command.cpp
  tune_command.cpp
  merge_command.cpp
  sweep_options.cpp
  bench_command.cpp
)
target_include_directories(eulerlab PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab PRIVATE eulerlab_studies eulerlab_reference eulerlab_sim eulerlab_flags CLI11::CLI11 nlohmann_json::nlohmann_json)
