# stylc_bench_shadow: shadow(L)'s knobs (quality.shadow_resolution, shadow_filter, shadow_bias)
# against visibility by ray casting in double precision (tests/independent/shadow_reference.h,
# Embree), with the shadow pass's and the style's GPU time at 1080p; shadow.md and a Pareto plot
# (scripts/measure-accuracy.sh runs it).
if(NOT TARGET stylc_bench_common OR NOT TARGET stylc_independent)
  message(STATUS "bench/shadow: skipped, bench/common or tests/independent is missing")
  return()
endif()
add_executable(stylc_bench_shadow shadow_main.cpp)
target_link_libraries(stylc_bench_shadow PRIVATE stylc_bench_common stylc_independent)
target_include_directories(stylc_bench_shadow PRIVATE ${CMAKE_SOURCE_DIR}/tests)
