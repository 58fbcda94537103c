add_executable(eulerlab
  main.cpp
)
target_link_libraries(eulerlab PRIVATE eulerlab_sim eulerlab_flags CLI11::CLI11)
