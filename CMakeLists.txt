cmake_minimum_required(VERSION 3.25)
project(eulerlab VERSION 0.1.0 LANGUAGES C CXX)

# Flags live on an interface target that the project's own targets link, never globally.
# -O3 and -fno-math-errno let GCC 12 vectorise the step loops (sqrt without errno);
# -ffp-contract=off keeps FMA contraction from changing rounding, so the fast path and
# the literal port of the book agree bit for bit even with -march=native.
add_library(eulerlab_flags INTERFACE)
target_compile_features(eulerlab_flags INTERFACE cxx_std_20)
target_compile_options(eulerlab_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow
  $<$<CONFIG:Release>:-O3>
  -fno-math-errno -ffp-contract=off)
option(EULERLAB_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
if(EULERLAB_NATIVE)
  target_compile_options(eulerlab_flags INTERFACE -march=native)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode arkode nvecserial)
find_package(GSL REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)
option(EULERLAB_BENCHMARKS "Build the stage micro-benchmarks (benchmarks/, Google Benchmark)" ${benchmark_FOUND})

enable_testing()

add_subdirectory(sim)
add_subdirectory(reference)
add_subdirectory(studies)
add_subdirectory(cli)
add_subdirectory(tests)
if(EULERLAB_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
