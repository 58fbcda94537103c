add_library(eulerlab_sim STATIC
  scene.cpp
  scene_limits.cpp
  closest_name.cpp
  plan.cpp
  scene_toml.cpp
  force_stages.cpp
  world.cpp
  obstacle_grid.cpp
  contacts.cpp
  integrators.cpp
  fused_kick.cpp
  drag_scale.cpp
  step.cpp
  particle_step.cpp
  first_entry.cpp
  split_contacts.cpp
  adaptive_step.cpp
  stability.cpp
  run.cpp
  worker_pool.cpp
  isa.cpp
  blocked_world.cpp
  csv.cpp
  book_port.cpp
)
target_include_directories(eulerlab_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab_sim PRIVATE eulerlab_flags)
target_link_libraries(eulerlab_sim PRIVATE tomlplusplus::tomlplusplus)
target_link_libraries(eulerlab_sim PUBLIC Threads::Threads)
