# The param table against every stage that knows params (docs/compiler.md, "Adding a param").
include(GoogleTest)
add_executable(stylc_params_tests params_test.cpp)
target_link_libraries(stylc_params_tests PRIVATE stylc_fit stylegen stylc_independent nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_include_directories(stylc_params_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/independent)
gtest_discover_tests(stylc_params_tests TEST_PREFIX "params." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
