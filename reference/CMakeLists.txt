add_library(eulerlab_reference STATIC
  reference.cpp
  loads.cpp
  geometry.cpp
  particle_problem.cpp
  merged_roots.cpp
  contact_resolution.cpp
  bracket_root.cpp
  sundials_common.cpp
  serial_ops.cpp
  cvode_backend.cpp
  arkode_backend.cpp
  gsl_backend.cpp
  driver.cpp
  compare.cpp
)
target_include_directories(eulerlab_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eulerlab_reference
  PUBLIC eulerlab_sim
  PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial GSL::gsl eulerlab_flags)

# Cost of the reference per particle on a book-text-like scene (reported, not a test).
add_executable(eulerlab_reference_cost measure_cost.cpp)
target_link_libraries(eulerlab_reference_cost PRIVATE eulerlab_reference eulerlab_flags)
target_compile_definitions(eulerlab_reference_cost PRIVATE EULERLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
