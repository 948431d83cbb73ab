# Running a compiled style: its manifest as a plan, the renderer (G-buffer + style pass with
# uniforms from the camera) and validation against the CPU reference.
add_library(stylc_style_runtime STATIC
  src/style_plan.cpp
  src/spirv_reflection.cpp
  src/style_renderer.cpp
  src/validation.cpp
  src/image_passes.cpp
  src/view_json.cpp
  src/scene_renderer.cpp)
target_include_directories(stylc_style_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stylc_style_runtime
  PUBLIC stylc_runtime stylc_compiler stylc_reference
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::SPIRV_CROSS_C)
target_compile_options(stylc_style_runtime PRIVATE -Wno-missing-field-initializers)

add_executable(stylc_style_tests
  tests/style_test_support.cpp
  tests/style_render_test.cpp
  tests/parametrization_test.cpp
  tests/metamorphic_test.cpp
  tests/golden_image_test.cpp
  tests/stylrun_cli_test.cpp
  tests/stylrun_hostile_test.cpp
  tests/row_order_test.cpp
  tests/forward_test.cpp
  tests/noise_test.cpp
  tests/hard_cases_test.cpp
  tests/lic_test.cpp
  tests/gbuffer_fixture.cpp
  tests/hard_cases_blend_test.cpp
  tests/hard_cases_maps_test.cpp
  tests/hard_cases_curvature_test.cpp
  tests/hard_cases_lic_test.cpp
  tests/hard_cases_mesh_test.cpp
  tests/continuity_test.cpp
  tests/hard_cases_every_node_test.cpp
  tests/corpus_test.cpp
  tests/distance_test.cpp
  tests/hard_cases_distance_test.cpp
  tests/shadow_test.cpp
  tests/scene_test.cpp)
target_link_libraries(stylc_style_tests PRIVATE stylc_style_runtime stylc_runtime_test_support GTest::gtest_main
                      nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_include_directories(stylc_style_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tests)
target_compile_definitions(stylc_style_tests PRIVATE STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           STYLRUN_BINARY="$<TARGET_FILE:stylrun>" STYLC_BINARY="$<TARGET_FILE:stylc>")
add_dependencies(stylc_style_tests stylrun stylc)
gtest_discover_tests(stylc_style_tests TEST_PREFIX "style." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
