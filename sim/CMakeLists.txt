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
# The kick with the ground folded in (sim/fused_kick.h), in double: GCC 12 puts the
# arithmetic of each arm of "the ground's force if it was met, else the loads" under a
# branch, then refuses to if-convert it back because a floating-point operation might
# trap, and the loop stays scalar. Nothing here reads the floating-point exception flags,
# so this file tells GCC that operations do not trap; every operation keeps its IEEE
# result (the value-changing options, -ffast-math's, stay off), which BookPort.* and
# IsaPaths.* check. (contacts.cpp keeps the default: there the double ground stage left
# scalar, with its branches, is faster than two-lane SSE2 code dividing in every lane.)
set_source_files_properties(fused_kick.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(eulerlab_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab_sim PRIVATE eulerlab_flags)
target_link_libraries(eulerlab_sim PRIVATE tomlplusplus::tomlplusplus)
target_link_libraries(eulerlab_sim PUBLIC Threads::Threads)
