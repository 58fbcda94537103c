include(GoogleTest)

add_executable(eulerlab_tests
  test_rng.cpp
)
target_link_libraries(eulerlab_tests PRIVATE eulerlab_sim eulerlab_flags GTest::gtest_main)
gtest_discover_tests(eulerlab_tests DISCOVERY_TIMEOUT 60)
