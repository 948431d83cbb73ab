# The shared harness of bench/ (see include/bench/harness.h): compile with quality overrides,
# render at WxH, GPU-timestamp timing, error against the double-precision reference, SPIR-V
# counts, markdown tables, PNGs and Pareto plots.
find_package(CLI11 2.1 CONFIG REQUIRED)
add_library(stylc_bench_common STATIC
  src/bitmap_font.cpp
  src/compile.cpp
  src/error_metrics.cpp
  src/machine.cpp
  src/markdown.cpp
  src/options.cpp
  src/plot.cpp
  src/scene.cpp
  src/timing.cpp)
target_include_directories(stylc_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stylc_bench_common PUBLIC stylc_style_runtime PRIVATE PkgConfig::OIIO CLI11::CLI11)
target_compile_definitions(stylc_bench_common PRIVATE STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(stylc_bench_common PRIVATE -Wno-missing-field-initializers)

# What can be checked without timing: error metrics, the Pareto front, the plot writer.
add_executable(stylc_bench_common_tests tests/bench_common_test.cpp)
target_link_libraries(stylc_bench_common_tests PRIVATE stylc_bench_common GTest::gtest_main)
add_test(NAME bench.common COMMAND stylc_bench_common_tests)
