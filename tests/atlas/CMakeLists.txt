# The atlas against maps computed from their definitions (docs/style-format.md), independently of
# the compiler's reader and baker: exact_atlas_test.cpp.
add_executable(stylc_exact_atlas_tests exact_atlas_test.cpp)
target_link_libraries(stylc_exact_atlas_tests PRIVATE GTest::gtest_main yaml-cpp nlohmann_json::nlohmann_json PkgConfig::OIIO)
target_compile_definitions(stylc_exact_atlas_tests PRIVATE STYLC_BINARY="$<TARGET_FILE:stylc>" STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(stylc_exact_atlas_tests stylc)
gtest_discover_tests(stylc_exact_atlas_tests TEST_PREFIX "atlas." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
