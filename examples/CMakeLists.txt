# Clients that run stylc's output where engines run it, each compared with stylrun by
# clients_test.cpp (docs/integration.md): OpenGL 3.3 (opengl/, stylgl), three.js in headless
# Chromium (three/, node render.mjs, its npm packages installed by scripts/install-deps.sh) and
# Godot 3 (godot/, render.sh: godot3 under xvfb-run).
# Skipped, with a message, where libepoxy is missing, and Godot's where godot3 or xvfb-run is
# (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
if(NOT EPOXY_FOUND)
  message(STATUS "examples: no libepoxy (libepoxy-dev): the client tests are not built")
  return()
endif()
add_subdirectory(opengl)

add_executable(stylc_client_tests clients_test.cpp)
target_link_libraries(stylc_client_tests PRIVATE stylc_compiler GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(stylc_client_tests PRIVATE
  STYLGL_BINARY="$<TARGET_FILE:stylgl>" STYLRUN_BINARY="$<TARGET_FILE:stylrun>"
  STYLC_BINARY="$<TARGET_FILE:stylc>" STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(stylc_client_tests stylgl stylrun stylc)
find_program(GODOT3 godot3)
find_program(XVFB_RUN xvfb-run)
if(GODOT3 AND XVFB_RUN)
  target_compile_definitions(stylc_client_tests PRIVATE STYLC_WITH_GODOT=1)
else()
  message(STATUS "examples: no godot3 or xvfb-run: the Godot client tests are not built")
endif()
include(GoogleTest)
# llvmpipe for OpenGL: the same software rasterizer on every machine, whatever GPU it has.
gtest_discover_tests(stylc_client_tests TEST_PREFIX "clients." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     PROPERTIES ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1;EGL_PLATFORM=surfaceless" DISCOVERY_TIMEOUT 60)
# The three.js page server's refusals (files outside the list, traversal, symlinks, a foreign Host).
add_test(NAME clients.three.server COMMAND node --test ${CMAKE_SOURCE_DIR}/examples/three/serve_test.mjs)
