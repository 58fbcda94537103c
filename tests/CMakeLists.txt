include(GoogleTest)

add_executable(eulerlab_tests
  test_rng.cpp
  test_libc_rand.cpp
  test_integrators.cpp
  test_adaptive_together.cpp
  test_contacts.cpp
  test_book_port.cpp
  test_obstacle_grid.cpp
  test_cell_contacts.cpp
  test_cache_blocks.cpp
  test_run.cpp
  test_threads.cpp
  test_isa.cpp
  test_forces.cpp
  test_hard_cases.cpp
  test_scene_toml.cpp
  test_study_geometry.cpp
  test_split.cpp
  test_contact_broadphase.cpp
)
target_link_libraries(eulerlab_tests PRIVATE eulerlab_sim eulerlab_flags GTest::gtest_main)
target_compile_definitions(eulerlab_tests PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(eulerlab_tests DISCOVERY_TIMEOUT 60)

# The reference solvers (reference/): closed forms, cross-checks, events.
add_executable(eulerlab_reference_tests
  test_closed_forms.cpp
  test_reference_events.cpp
  test_reference_notch.cpp
  test_reference_hop.cpp
  test_reference.cpp
  test_reference_internals.cpp
  test_hermite_dense.cpp
  test_split_order.cpp
  test_split_shell.cpp
)
target_link_libraries(eulerlab_reference_tests PRIVATE eulerlab_reference eulerlab_fit eulerlab_flags GTest::gtest_main
  SUNDIALS::nvecserial)
target_compile_definitions(eulerlab_reference_tests PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(eulerlab_reference_tests DISCOVERY_TIMEOUT 60)

# The least-squares fits of the studies (studies/fit.h) and the drag fall's leading error
# terms (studies/drag_fall_error.h).
add_executable(eulerlab_fit_tests test_fit.cpp test_drag_fall_error.cpp)
target_link_libraries(eulerlab_fit_tests PRIVATE eulerlab_studies eulerlab_flags GTest::gtest_main)
gtest_discover_tests(eulerlab_fit_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli.bench
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bench.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME cli.threads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_threads.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
add_test(NAME cli.exit_codes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
# The corpus of bad inputs: exit status, message at FILE:LINE:COL, nothing written.
add_test(NAME cli.bad_inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
# Output files: written through to devices and FIFOs, through symbolic links, removed on
# a fatal signal; the closing line of run.
add_test(NAME cli.outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)

# Tuning (studies/tune.h): reading a sweep at a tolerance; `eulerlab tune`: a
# recommendation within the tolerance, exit 2 for bad input. The error budget
# (studies/budget.h) on a small scene.
add_executable(eulerlab_tune_tests test_tune.cpp test_budget.cpp test_agreement.cpp)
target_link_libraries(eulerlab_tune_tests PRIVATE eulerlab_studies eulerlab_flags GTest::gtest_main)
target_compile_definitions(eulerlab_tune_tests PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(eulerlab_tune_tests DISCOVERY_TIMEOUT 60)
add_test(NAME cli.tune
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_tune.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.tune PROPERTIES TIMEOUT 300)
# Parallel sweeps and shards: 1 against 3 threads, 2 and 3 shards merged against one run,
# for a quick study and for tune; bad shards and merges are exit 2 (README, "Threads and
# shards of a sweep").
add_test(NAME cli.sweep_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shards.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.sweep_shards PROPERTIES TIMEOUT 300)

# Quick studies and their regression thresholds: each study runs at its quick size into
# one results folder; the check then compares every summary with tests/thresholds.toml.
set(EULERLAB_QUICK_RESULTS ${CMAKE_BINARY_DIR}/quick-results)
function(eulerlab_quick_study name)
  add_test(NAME study.${name}
           COMMAND $<TARGET_FILE:eulerlab> study ${name} --quick --out ${EULERLAB_QUICK_RESULTS})
  set_tests_properties(study.${name} PROPERTIES FIXTURES_SETUP quick_studies TIMEOUT 300)
endfunction()
# (one eulerlab_quick_study(NAME) line per study, in tests/quick_studies.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/quick_studies.cmake)
add_test(NAME study.thresholds
         COMMAND $<TARGET_FILE:eulerlab> check ${CMAKE_CURRENT_SOURCE_DIR}/thresholds.toml ${EULERLAB_QUICK_RESULTS})
set_tests_properties(study.thresholds PROPERTIES FIXTURES_REQUIRED quick_studies)


add_test(NAME cli.check_fails_out_of_bounds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fails.sh $<TARGET_FILE:eulerlab>)

# Figures draw what they claim: the comparison plot's series are connected lines.
add_test(NAME report.plot_series
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot_series.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes
                 ${PROJECT_SOURCE_DIR}/reports)
add_test(NAME report.hygiene
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_hygiene.sh $<TARGET_FILE:eulerlab> ${EULERLAB_QUICK_RESULTS}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(report.hygiene PROPERTIES FIXTURES_REQUIRED quick_studies)

# The report as a reader meets it: rendered in headless Chromium, every image loaded and
# no link dead (skipped when Chromium is absent).
add_test(NAME report.page
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_page.sh $<TARGET_FILE:eulerlab> ${CMAKE_BINARY_DIR}/quick-report)
set_tests_properties(report.page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# Reproducible report: the quick report again, beside a CPU hog, has the same bytes as the
# page test's once measured time is taken out (README, "Output files"); after report.page,
# whose report it reuses.
add_test(NAME report.repro
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repro_report.sh $<TARGET_FILE:eulerlab> ${CMAKE_BINARY_DIR}/quick-report)
set_tests_properties(report.repro PROPERTIES DEPENDS report.page TIMEOUT 900)

# `eulerlab check`, the CI gate: input it refuses (exit 2, the file named), its JUnit
# report, and the recipe of gating a scene of one's own with compare's summary.
add_executable(eulerlab_check_tests test_check.cpp test_impact_speeds.cpp)
target_link_libraries(eulerlab_check_tests PRIVATE eulerlab_studies eulerlab_flags GTest::gtest_main)
gtest_discover_tests(eulerlab_check_tests DISCOVERY_TIMEOUT 60)
add_test(NAME cli.check_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_inputs.sh $<TARGET_FILE:eulerlab>)
add_test(NAME cli.check_junit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_junit.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)

# Fuzz targets for the scene loader and the CLI options, with short mutation runs.
add_subdirectory(fuzz)
