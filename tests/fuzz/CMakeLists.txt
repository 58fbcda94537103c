# Fuzzing the scene loader, the shared CLI options and the readers of `check`
# (README, "Sanitizers and fuzzing").
#
# A target is a libFuzzer entry point (LLVMFuzzerTestOneInput). With EULERLAB_FUZZ (clang,
# `make fuzz`) each is linked with libFuzzer; otherwise with mutation_loop.cpp, a blind
# mutation loop that g++ builds, and a short seeded run of it is part of ctest.
set(EULERLAB_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

function(eulerlab_fuzz_target name)
  if(EULERLAB_FUZZ)
    add_executable(${name} ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${ARGN} mutation_loop.cpp)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_link_libraries(${name} PRIVATE eulerlab_sim eulerlab_flags)
endfunction()

eulerlab_fuzz_target(fuzz_scene fuzz_scene.cpp)
# cli_common.cpp is part of the eulerlab executable, not of a library: compiled here too.
eulerlab_fuzz_target(fuzz_cli_options fuzz_cli_options.cpp ${PROJECT_SOURCE_DIR}/cli/cli_common.cpp)
target_link_libraries(fuzz_cli_options PRIVATE CLI11::CLI11)
# The readers of `check` without the rest of eulerlab_studies (and its solvers).
eulerlab_fuzz_target(fuzz_check fuzz_check.cpp
  ${PROJECT_SOURCE_DIR}/studies/thresholds.cpp ${PROJECT_SOURCE_DIR}/studies/summary_file.cpp
  ${PROJECT_SOURCE_DIR}/studies/regular_file.cpp ${PROJECT_SOURCE_DIR}/studies/junit.cpp)
target_link_libraries(fuzz_check PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

if(NOT EULERLAB_FUZZ)
  # Seconds each: the seeds (shipped scenes and the ones here) and 20000 mutated inputs.
  add_test(NAME fuzz.scene_mutations
           COMMAND fuzz_scene --runs 20000 --seed 1 --dict ${EULERLAB_FUZZ_DIR}/scene.dict
                   ${PROJECT_SOURCE_DIR}/scenes ${EULERLAB_FUZZ_DIR}/scene_seeds)
  add_test(NAME fuzz.cli_options_mutations
           COMMAND fuzz_cli_options --runs 20000 --seed 1 --dict ${EULERLAB_FUZZ_DIR}/cli.dict
                   ${EULERLAB_FUZZ_DIR}/cli_seeds)
  add_test(NAME fuzz.check_mutations
           COMMAND fuzz_check --runs 20000 --seed 1 --dict ${EULERLAB_FUZZ_DIR}/check.dict
                   ${EULERLAB_FUZZ_DIR}/check_seeds)
  set_tests_properties(fuzz.scene_mutations fuzz.cli_options_mutations fuzz.check_mutations PROPERTIES TIMEOUT 120)
endif()
