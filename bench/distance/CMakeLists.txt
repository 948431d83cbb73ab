# stylc_bench_distance: the distance passes' floods (jump flooding) against an exact Euclidean
# distance transform (tests/independent/distance_reference.h, written from the format's text), per
# knob, with their time at 1080p and a brute-force search of the same radius; distance.md and one
# Pareto plot per style (scripts/measure-accuracy.sh runs it).
if(NOT TARGET stylc_bench_common OR NOT TARGET stylc_independent)
  message(STATUS "bench/distance: skipped, bench/common or tests/independent is missing")
  return()
endif()
add_executable(stylc_bench_distance distance_main.cpp flood_error.cpp brute_force.cpp)
target_link_libraries(stylc_bench_distance PRIVATE stylc_bench_common stylc_independent)
target_include_directories(stylc_bench_distance PRIVATE ${CMAKE_SOURCE_DIR}/tests)
