# stylc_bench_lic: the LIC styles' passes against their frozen baseline (baseline/, the compiler's
# output before the LIC rework) and the faster settings against each default; lic.md
# (scripts/measure-accuracy.sh runs it). It reads styles/ and bench/lic/baseline from the source tree.
if(NOT TARGET stylc_bench_common)
  message(STATUS "bench/lic: skipped, bench/common is missing")
  return()
endif()
add_executable(stylc_bench_lic lic_main.cpp)
target_link_libraries(stylc_bench_lic PRIVATE stylc_bench_common)
