# The grammar-based random style generator (issue #5, section 4), its fixed-seed sample and
# metamorphic pairs in ctest ("stylegen." tests), and the long-run command line stylegen_run
# (scripts/fuzz-styles.sh, `make fuzz-styles`).
include(GoogleTest)

# The generator and the rewrites: no compiler, no Vulkan (it must not share the code it tests).
add_library(stylegen STATIC style_model.cpp style_generator.cpp rewrites.cpp known_bugs.cpp)
target_include_directories(stylegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Compile, render with validation, compare with the CPU reference.
add_library(stylegen_check STATIC style_check.cpp)
target_link_libraries(stylegen_check PUBLIC stylegen stylc_style_runtime)
target_compile_options(stylegen_check PRIVATE -Wno-missing-field-initializers)

add_executable(stylegen_tests generator_test.cpp sample_test.cpp metamorphic_pairs_test.cpp regression_test.cpp)
target_link_libraries(stylegen_tests PRIVATE stylegen_check stylc_runtime_test_support GTest::gtest_main)
target_include_directories(stylegen_tests PRIVATE ${CMAKE_SOURCE_DIR}/runtime/tests)
target_compile_definitions(stylegen_tests PRIVATE STYLEGEN_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
gtest_discover_tests(stylegen_tests TEST_PREFIX "stylegen." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

add_executable(stylegen_run stylegen_run.cpp)
target_link_libraries(stylegen_run PRIVATE stylegen_check)
