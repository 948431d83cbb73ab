# The cost studies (docs/accuracy-vs-time.md): each program takes --out DIR.
#   stylc_bench_ladder       DIR/ladder.md, DIR/coverage.md  (pay for what you use)
#   stylc_bench_compile      DIR/compile.md                  (compile cost per stage)
#   stylc_bench_artist_loop  DIR/artist-loop.md              (edit to image at 512x512)
# They read styles/ and bench/ from the source tree; the helpers come from bench/fusion.
# It needs the shared harness (bench/common).
if(NOT TARGET stylc_bench_common)
  message(STATUS "bench/cost: skipped, bench/common is missing")
  return()
endif()
set(study_helpers ${CMAKE_SOURCE_DIR}/bench/fusion)
foreach(study ladder compile artist_loop)
  add_executable(stylc_bench_${study} ${study}_main.cpp process_timer.cpp)
  target_include_directories(stylc_bench_${study} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${study_helpers})
  target_link_libraries(stylc_bench_${study} PRIVATE stylc_bench_common)
  target_compile_options(stylc_bench_${study} PRIVATE -Wno-missing-field-initializers)
  target_compile_definitions(stylc_bench_${study} PRIVATE
    STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STYLC_BINARY="$<TARGET_FILE:stylc>"
    STYLRUN_BINARY="$<TARGET_FILE:stylrun>" GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
  add_dependencies(stylc_bench_${study} stylc stylrun)
endforeach()
