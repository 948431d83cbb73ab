# Checks written from the docs alone, sharing no code with the compiler: the atlas against maps
# computed from their definitions (exact_atlas_test.cpp), and stylrun's images against the style
# evaluated from its file (style_reference_test.cpp; the exact distances it reads are checked on
# analytic G-buffers by distance_reference_test.cpp shadow_reference_test.cpp). Both read the style with yaml-cpp and the
# images with OpenImageIO.
find_package(embree 3 REQUIRED CONFIG)
add_library(stylc_independent STATIC distance_reference.cpp exact_maps.cpp gbuffer_reference.cpp harness.cpp
                                          lic_reference.cpp noise_reference.cpp shadow_reference.cpp style_reference.cpp)
target_link_libraries(stylc_independent PUBLIC GTest::gtest yaml-cpp nlohmann_json::nlohmann_json PkgConfig::OIIO embree)
# The exported mesh's triangles for shadow(L)'s rays, apart: stylrun's library holds tinygltf's
# implementation too.
add_library(stylc_independent_mesh STATIC mesh_file.cpp)
target_link_libraries(stylc_independent_mesh PUBLIC stylc_independent nlohmann_json::nlohmann_json)
target_compile_definitions(stylc_independent PUBLIC STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(stylc_exact_atlas_tests exact_atlas_test.cpp)
target_link_libraries(stylc_exact_atlas_tests PRIVATE stylc_independent GTest::gtest_main)
target_compile_definitions(stylc_exact_atlas_tests PRIVATE STYLC_BINARY="$<TARGET_FILE:stylc>")
add_dependencies(stylc_exact_atlas_tests stylc)
gtest_discover_tests(stylc_exact_atlas_tests TEST_PREFIX "independent." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

if(STYLC_WITH_RUNTIME)
  find_package(Eigen3 3.4 CONFIG REQUIRED)
  add_library(stylc_independent_smoothing STATIC smoothing_reference.cpp)
  target_link_libraries(stylc_independent_smoothing PUBLIC Eigen3::Eigen)
  add_executable(stylc_style_reference_tests style_reference_test.cpp distance_reference_test.cpp shadow_reference_test.cpp
                                             surface_scale_reference_test.cpp)
  target_link_libraries(stylc_style_reference_tests PRIVATE stylc_independent stylc_independent_mesh
                                                            stylc_independent_smoothing GTest::gtest_main)
  target_compile_definitions(stylc_style_reference_tests PRIVATE STYLRUN_BINARY="$<TARGET_FILE:stylrun>")
  add_dependencies(stylc_style_reference_tests stylrun)
  gtest_discover_tests(stylc_style_reference_tests TEST_PREFIX "independent." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60)

  # The surface smoothing's exact solve, against stylrun's library called in-process.
  add_executable(stylc_smoothing_reference_tests smoothing_reference_test.cpp)
  target_link_libraries(stylc_smoothing_reference_tests PRIVATE stylc_independent_smoothing stylc_runtime GTest::gtest_main)
  target_compile_definitions(stylc_smoothing_reference_tests PRIVATE STYLRUN_TEST_MESH_DIR="${STYLRUN_TEST_MESH_DIR}")
  gtest_discover_tests(stylc_smoothing_reference_tests TEST_PREFIX "independent.")
endif()
