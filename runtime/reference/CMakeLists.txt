# The CPU reference: evaluates a compiled style on a G-buffer in double precision, and compares
# images. Needs no Vulkan, so its tests run on analytic G-buffers too.
add_library(stylc_reference STATIC
  uniform_values.cpp
  reference_evaluator.cpp
  distance_twin.cpp
  shadow_twin.cpp
  image_compare.cpp
  analytic_gbuffer.cpp
  hard_gbuffer.cpp
  distance_hard_gbuffers.cpp)
target_include_directories(stylc_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stylc_reference PUBLIC stylc_compiler)

add_executable(stylc_reference_tests reference_test.cpp hard_gbuffer_reference_test.cpp distance_hard_reference_test.cpp)
target_link_libraries(stylc_reference_tests PRIVATE stylc_reference GTest::gtest_main)
add_test(NAME reference COMMAND stylc_reference_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
