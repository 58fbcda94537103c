# Micro-benchmarks of the step's stages (Google Benchmark). Not registered with ctest:
# timings are not tests (README, "Speed").
add_executable(eulerlab_stage_benchmarks stage_benchmarks.cpp)
target_link_libraries(eulerlab_stage_benchmarks PRIVATE eulerlab_sim eulerlab_flags benchmark::benchmark)
target_compile_definitions(eulerlab_stage_benchmarks PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# The fused kick as Eigen::Array expressions against the hand loop (README, "Speed").
add_executable(eulerlab_eigen_kick_benchmarks eigen_kick_benchmarks.cpp)
target_link_libraries(eulerlab_eigen_kick_benchmarks PRIVATE eulerlab_sim eulerlab_flags benchmark::benchmark Eigen3::Eigen)
target_compile_definitions(eulerlab_eigen_kick_benchmarks PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
