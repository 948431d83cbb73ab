# A project using stylc as a build step, against an installed stylc (find_package). ctest builds
# it with Ninja and with Unix Makefiles (tests/cmake/consumer_test.sh).
cmake_minimum_required(VERSION 3.20)
project(stylc_consumer CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(stylc 0.1 REQUIRED)

# Every style for two targets; each style is one custom command with stylc's depfile, so
# editing a style or an image it reads rebuilds that style alone.
stylc_add_style(game_styles
  STYLES styles/toon.yaml styles/rim.yaml styles/skin.yaml
  TARGETS glsl spirv
  OPTIONS -O)

# The compiler library in an engine: compile at run time, for hot reload (docs/embedding.md).
add_executable(hot_reload ../embed/hot_reload.cpp)
target_link_libraries(hot_reload PRIVATE stylc::compiler)
