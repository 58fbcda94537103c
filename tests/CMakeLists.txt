include(GoogleTest)

add_executable(eulerlab_tests
  test_rng.cpp
  test_integrators.cpp
  test_contacts.cpp
  test_book_port.cpp
  test_run.cpp
  test_forces.cpp
  test_scene_toml.cpp
)
target_link_libraries(eulerlab_tests PRIVATE eulerlab_sim eulerlab_flags GTest::gtest_main)
target_compile_definitions(eulerlab_tests PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(eulerlab_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli.exit_codes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:eulerlab> ${PROJECT_SOURCE_DIR}/scenes)
