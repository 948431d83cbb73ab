# Unit tests of the compiler's stages, one file per concept, plus the golden and bad-input suites
# (tests/ at the top level holds their data).
include(GoogleTest)

add_executable(stylc_unit_tests
  test_util.cpp
  suggest_test.cpp
  diagnostics_test.cpp
  expr_parser_test.cpp
  resolver_test.cpp
  map_baker_test.cpp
  atlas_test.cpp
  std140_test.cpp
  template_library_test.cpp
  fold_constants_test.cpp
  remove_identity_maps_test.cpp
  eliminate_common_subexpressions_test.cpp
  eliminate_dead_code_test.cpp
  requirements_test.cpp
  glsl_writer_test.cpp
  spirv_test.cpp
  solid_noise_test.cpp
  zoom_noise_test.cpp
  output_test.cpp
  lic_kernel_test.cpp
  distance_kernel_test.cpp
  partition_test.cpp
  acos_approx_test.cpp
  quality_knobs_test.cpp
  ir_text_test.cpp
  verify_test.cpp
  op_table_test.cpp
  pass_graph_test.cpp
  forward_mode_test.cpp
  target_test.cpp
  godot_target_test.cpp
  style_edit_test.cpp)
# Eigen's FFT: the zoom-coherent noise's spectrum (zoom_noise_test.cpp).
find_package(Eigen3 3.4 CONFIG REQUIRED)
target_link_libraries(stylc_unit_tests PRIVATE stylc_compiler GTest::gtest_main PkgConfig::OIIO Eigen3::Eigen)
# The stages' own tests see the stages' headers; nothing else outside src/ does.
target_include_directories(stylc_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_compile_definitions(stylc_unit_tests PRIVATE STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# One ctest entry for the whole binary: each test takes milliseconds, while starting a process
# that links OpenImageIO (and its ~260 shared libraries) takes a third of a second here.
add_test(NAME compiler.unit COMMAND stylc_unit_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
