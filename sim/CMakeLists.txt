add_library(eulerlab_sim STATIC
  scene.cpp
  plan.cpp
)
target_include_directories(eulerlab_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab_sim PRIVATE eulerlab_flags)
