# The OpenGL 3.3 client (docs/integration.md): stylc's glsl330 output run by Mesa's OpenGL on EGL
# without a window; examples/clients_test.cpp compares it with stylrun.
find_package(nlohmann_json REQUIRED)
add_executable(stylgl main.cpp egl_context.cpp gltf_mesh.cpp scene_runner.cpp style_runner.cpp)
target_link_libraries(stylgl PRIVATE PkgConfig::EPOXY stylc_compiler nlohmann_json::nlohmann_json glm::glm)
set_target_properties(stylgl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
