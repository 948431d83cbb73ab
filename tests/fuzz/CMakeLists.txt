# Hostile input (issue #5 section 4). Two parts:
# - stylc_fuzz_replay_tests, a plain GoogleTest built in every configuration: the fuzz contract
#   (fuzz_contract.h) over the regression corpus regressions/ and the bad-input goldens;
# - with -DSTYLC_FUZZ=ON and clang: the libFuzzer target stylc_fuzz_compile over the whole
#   compiler, run by scripts/fuzz.sh (-DSTYLC_SANITIZE=ON adds ASan and UBSan to everything).
include(GoogleTest)

add_library(stylc_fuzz_contract STATIC fuzz_contract.cpp)
target_link_libraries(stylc_fuzz_contract PUBLIC stylc_compiler)

add_executable(stylc_fuzz_replay_tests replay_test.cpp)
target_link_libraries(stylc_fuzz_replay_tests PRIVATE stylc_fuzz_contract GTest::gtest_main)
gtest_discover_tests(stylc_fuzz_replay_tests TEST_PREFIX "fuzz." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60)

if(STYLC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STYLC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback from the compiler's own code (the Debian libraries it links are not
  # instrumented: yaml-cpp, glslang and SPIRV-Tools run, but do not guide the fuzzer).
  foreach(t stylc_compiler stylc_fuzz_contract)
    target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_executable(stylc_fuzz_compile fuzz_compile.cpp)
  target_compile_options(stylc_fuzz_compile PRIVATE -fsanitize=fuzzer)
  target_link_options(stylc_fuzz_compile PRIVATE -fsanitize=fuzzer)
  target_link_libraries(stylc_fuzz_compile PRIVATE stylc_fuzz_contract)
endif()
