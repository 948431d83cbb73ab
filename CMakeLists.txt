cmake_minimum_required(VERSION 3.25)
project(stylc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(STYLC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STYLC_MUTANTS "Compile in the deliberate compiler faults of the mutant run (make mutants; test only)" OFF)
if(STYLC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package (scripts/install-deps.sh installs them).
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
include(GNUInstallDirs)
# OpenImageIO's own CMake config names /usr/include/opencv4 (absent without libopencv-dev).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# SPIRV-Cross's C API (Debian libspirv-cross-c-shared-dev): reflection of shaders a manifest names.
pkg_check_modules(SPIRV_CROSS_C REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
find_package(GTest REQUIRED)

# -Werror=switch: a switch over an enum that misses a case is an error, not a warning and a
# fall-through to a default value (the reference evaluator returned 0 for a missing op).
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Werror=switch)

enable_testing()
add_subdirectory(compiler)
# The CPU reference needs no Vulkan: it builds (and its tests run) even without the runtime.
add_subdirectory(runtime/reference)
option(STYLC_WITH_RUNTIME "Build the Vulkan runtime (stylrun)" ON)
if(STYLC_WITH_RUNTIME)
  add_subdirectory(runtime)
  # stylfit: a style inferred from painted examples (docs/fit.md); it renders with the runtime.
  add_subdirectory(fit)
endif()
add_subdirectory(tests)
# Clients that run stylc's output in other APIs and compare with stylrun (docs/integration.md).
option(STYLC_WITH_CLIENTS "Build the example clients (OpenGL 3.3 on EGL, three.js) and their tests" ON)
if(STYLC_WITH_RUNTIME AND STYLC_WITH_CLIENTS)
  add_subdirectory(examples)
endif()
# The Blender add-on and its tests (blender/, docs/blender.md); after examples/ for stylgl.
add_subdirectory(blender)
# Benchmarks (bench/) need the runtime; the libFuzzer target needs clang (-DSTYLC_FUZZ=ON).
option(STYLC_WITH_BENCH "Build the benchmarks of bench/" ON)
if(STYLC_WITH_RUNTIME AND STYLC_WITH_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
option(STYLC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(STYLC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
