# The fusion study (docs/accuracy-vs-time.md "Fusion"): stylc_bench_fusion --out DIR writes
# DIR/fusion.md. It reads styles/ and bench/ from the source tree.
# It needs the shared harness (bench/common).
if(NOT TARGET stylc_bench_common)
  message(STATUS "bench/fusion: skipped, bench/common is missing")
  return()
endif()
find_package(yaml-cpp CONFIG REQUIRED)
add_executable(stylc_bench_fusion
  fusion_main.cpp
  extra_pass.cpp
  layer_split.cpp)
target_include_directories(stylc_bench_fusion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stylc_bench_fusion PRIVATE stylc_bench_common yaml-cpp)
target_compile_options(stylc_bench_fusion PRIVATE -Wno-missing-field-initializers)
target_compile_definitions(stylc_bench_fusion PRIVATE STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The per-layer split rewrites generated GLSL: a unit test (no Vulkan) catches template changes.
add_executable(stylc_bench_fusion_tests tests/layer_split_test.cpp layer_split.cpp)
target_include_directories(stylc_bench_fusion_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stylc_bench_fusion_tests PRIVATE stylc_compiler yaml-cpp GTest::gtest_main)
add_test(NAME bench.fusion.layer_split COMMAND stylc_bench_fusion_tests)
