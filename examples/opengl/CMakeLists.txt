# The OpenGL 3.3 client (docs/integration.md): stylc's glsl330 output run by Mesa's OpenGL on EGL
# without a window, and its comparison with stylrun (opengl_client_test.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(nlohmann_json REQUIRED)
add_executable(stylgl main.cpp egl_context.cpp gltf_mesh.cpp style_runner.cpp)
target_link_libraries(stylgl PRIVATE PkgConfig::EPOXY stylc_compiler nlohmann_json::nlohmann_json glm::glm)
set_target_properties(stylgl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(stylc_opengl_client_tests opengl_client_test.cpp)
target_link_libraries(stylc_opengl_client_tests PRIVATE stylc_compiler GTest::gtest_main)
target_compile_definitions(stylc_opengl_client_tests PRIVATE
  STYLGL_BINARY="$<TARGET_FILE:stylgl>" STYLRUN_BINARY="$<TARGET_FILE:stylrun>"
  STYLC_BINARY="$<TARGET_FILE:stylc>" STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(stylc_opengl_client_tests stylgl stylrun stylc)
include(GoogleTest)
# llvmpipe: the same software rasterizer on every machine, whatever GPU it has.
gtest_discover_tests(stylc_opengl_client_tests TEST_PREFIX "opengl." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;EGL_PLATFORM=surfaceless" DISCOVERY_TIMEOUT 60)
