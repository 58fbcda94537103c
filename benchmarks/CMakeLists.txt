# Micro-benchmarks of the step's stages (Google Benchmark). Not registered with ctest:
# timings are not tests (README, "Speed").
add_executable(eulerlab_stage_benchmarks stage_benchmarks.cpp)
target_link_libraries(eulerlab_stage_benchmarks PRIVATE eulerlab_sim eulerlab_flags benchmark::benchmark)
target_compile_definitions(eulerlab_stage_benchmarks PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
