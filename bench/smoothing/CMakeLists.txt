# stylc_bench_smoothing: the surface smoothing (runtime/src/mesh_smoothing.cpp) priced against the
# exact sparse solve of tests/independent/smoothing_reference.h: error and time per number of
# conjugate-gradient iterations, per scale and mesh, and the load-time cost per mesh size
# (docs/accuracy-vs-time.md, "Surface scale").
if(NOT TARGET stylc_independent_smoothing OR NOT TARGET stylc_runtime)
  message(STATUS "bench/smoothing: skipped, the runtime or tests/independent is missing")
  return()
endif()
add_executable(stylc_bench_smoothing smoothing_main.cpp)
find_package(meshoptimizer CONFIG REQUIRED)
target_link_libraries(stylc_bench_smoothing PRIVATE stylc_runtime stylc_independent_smoothing meshoptimizer::meshoptimizer)
target_include_directories(stylc_bench_smoothing PRIVATE ${CMAKE_SOURCE_DIR}/tests/independent)
target_compile_definitions(stylc_bench_smoothing PRIVATE STYLRUN_TEST_MESH_DIR="${STYLRUN_TEST_MESH_DIR}")
