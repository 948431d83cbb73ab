# bench/fit: stylfit against ground truth on four meshes (docs/fit.md; make bench-fit).
if(NOT TARGET stylc_bench_common OR NOT TARGET stylc_fit)
  message(STATUS "bench/fit: skipped, bench/common or fit/ is missing")
  return()
endif()
find_package(CLI11 2.1 CONFIG REQUIRED)
add_executable(stylc_bench_fit fit_main.cpp matcap.cpp)
target_link_libraries(stylc_bench_fit PRIVATE stylc_fit stylc_bench_common CLI11::CLI11)
target_compile_definitions(stylc_bench_fit PRIVATE
  STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STYLRUN_TEST_MESH_DIR="${STYLRUN_TEST_MESH_DIR}")
