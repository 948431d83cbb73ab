# Hostile input (issue #5 section 4). Two parts:
# - stylc_fuzz_replay_tests, a plain GoogleTest built in every configuration: the fuzz contract
#   (fuzz_contract.h) over the regression corpus regressions/ and the bad-input goldens;
# - with -DSTYLC_FUZZ=ON and clang, the libFuzzer targets run by scripts/fuzz.sh
#   (-DSTYLC_SANITIZE=ON adds ASan and UBSan to everything): compile (the whole compiler),
#   front_end (up to the GLSL writers), structured (front end, with a mutator from the style
#   generator's grammar), image (PNG, EXR, TIFF reading), and with the runtime gltf, obj and
#   manifest (the loaders stylrun runs on other people's files).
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
  # Coverage feedback from stylc's own code (the Debian libraries it links are not instrumented:
  # yaml-cpp, glslang, SPIRV-Tools, libpng, tinygltf's nlohmann and OpenImageIO run, but do not
  # guide the fuzzer).
  foreach(t stylc_compiler stylc_fuzz_contract stylc_runtime stylc_style_runtime stylegen)
    if(TARGET ${t})
      target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
  # stylc_fuzz_NAME from fuzz_SOURCE.cpp with the given libraries and definitions.
  function(stylc_fuzz_target name source)
    cmake_parse_arguments(F "" "" "LIBS;DEFS" ${ARGN})
    add_executable(stylc_fuzz_${name} ${source})
    target_compile_options(stylc_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(stylc_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(stylc_fuzz_${name} PRIVATE ${F_LIBS})
    target_compile_definitions(stylc_fuzz_${name} PRIVATE ${F_DEFS})
  endfunction()
  stylc_fuzz_target(compile fuzz_compile.cpp LIBS stylc_fuzz_contract)
  stylc_fuzz_target(front_end fuzz_front_end.cpp LIBS stylc_fuzz_contract)
  stylc_fuzz_target(image fuzz_image.cpp LIBS stylc_compiler)
  if(TARGET stylc_runtime)
    stylc_fuzz_target(gltf fuzz_mesh.cpp LIBS stylc_runtime)
    stylc_fuzz_target(obj fuzz_mesh.cpp LIBS stylc_runtime DEFS STYLC_FUZZ_OBJ)
    stylc_fuzz_target(manifest fuzz_manifest.cpp LIBS stylc_style_runtime)
  endif()
  if(TARGET stylegen)
    stylc_fuzz_target(structured fuzz_structured.cpp LIBS stylc_fuzz_contract stylegen)
  endif()
endif()
