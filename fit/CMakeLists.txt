# stylfit: a style inferred from painted examples (docs/fit.md). The library renders G-buffers
# with the runtime, evaluates candidates with the compiler and the CPU reference, and fits maps
# with Eigen; the command line is a thin layer over it.
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(CLI11 2.1 CONFIG REQUIRED)

add_library(stylc_fit STATIC
  src/candidates.cpp
  src/fit.cpp
  src/layers.cpp
  src/map_banded.cpp
  src/map_held_out.cpp
  src/map_smooth.cpp
  src/report.cpp
  src/residuals.cpp
  src/sample.cpp
  src/scene.cpp
  src/select.cpp
  src/style_writer.cpp)
target_include_directories(stylc_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stylc_fit PUBLIC stylc_style_runtime Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(stylc_fit PRIVATE -Wno-missing-field-initializers)

add_executable(stylfit cli/main.cpp)
target_link_libraries(stylfit PRIVATE stylc_fit CLI11::CLI11)

# --- tests --------------------------------------------------------------------------------
add_executable(stylc_fit_tests tests/map_fit_test.cpp tests/sample_test.cpp)
target_link_libraries(stylc_fit_tests PRIVATE stylc_fit nlohmann_json::nlohmann_json GTest::gtest_main)
add_executable(stylc_fit_render_tests tests/fit_render_test.cpp)
target_link_libraries(stylc_fit_render_tests PRIVATE stylc_fit GTest::gtest_main)
target_compile_definitions(stylc_fit_render_tests PRIVATE
  STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" STYLRUN_TEST_MESH_DIR="${STYLRUN_TEST_MESH_DIR}"
  STYLFIT_BIN="$<TARGET_FILE:stylfit>" STYLRUN_BIN="$<TARGET_FILE:stylrun>" STYLC_BIN="$<TARGET_FILE:stylc>")
add_dependencies(stylc_fit_render_tests stylfit stylrun stylc)
include(GoogleTest)
gtest_discover_tests(stylc_fit_tests TEST_PREFIX "fit.")
gtest_discover_tests(stylc_fit_render_tests TEST_PREFIX "fit." PROPERTIES TIMEOUT 300)
