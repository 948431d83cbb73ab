# Cross-stage suites: golden files (good and bad inputs, and every example style) and the command
# line. Their data lives beside them; unit tests sit with their stage under compiler/.
include(GoogleTest)

add_executable(stylc_golden_tests golden/golden_test.cpp)
target_link_libraries(stylc_golden_tests PRIVATE stylc_compiler GTest::gtest)
add_test(NAME golden COMMAND stylc_golden_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

add_executable(stylc_cli_tests cli/cli_test.cpp)
target_link_libraries(stylc_cli_tests PRIVATE stylc_compiler GTest::gtest_main nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(stylc_cli_tests PRIVATE STYLC_BINARY="$<TARGET_FILE:stylc>")
add_dependencies(stylc_cli_tests stylc)
gtest_discover_tests(stylc_cli_tests TEST_PREFIX "cli." WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

add_subdirectory(schema)
add_subdirectory(independent)

# The mutant run is make mutants (its own build); here only its table and hooks must agree.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME mutants.TableAndHooksAgree COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutants/check_hooks.py)
endif()

# The grammar-based random style generator and its fixed-seed sample (needs the runtime).
if(STYLC_WITH_RUNTIME AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stylegen/CMakeLists.txt)
  add_subdirectory(stylegen)
  # The param table against every stage that knows params (needs stylfit, the generator, the runtime).
  add_subdirectory(params)
endif()

# Every row of the op table against the writers, both references, the generator, stylfit's
# candidates, the schema and the docs (after stylegen, whose library it links when built).
add_subdirectory(ops)

# The fuzz contract's replay test over tests/fuzz/regressions (every build); with -DSTYLC_FUZZ=ON
# the top level adds tests/fuzz itself, with its libFuzzer target.
if(NOT STYLC_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# The CMake package against a consumer project, with both generators (the sanitized build's
# library needs the sanitizer runtime in every program that links it, so it is left out there).
if(NOT STYLC_SANITIZE)
  foreach(generator "Ninja" "Unix Makefiles")
    string(REPLACE " " "_" id "${generator}")
    add_test(NAME cmake.consumer.${id}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                     "${generator}")
    set_tests_properties(cmake.consumer.${id} PROPERTIES RESOURCE_LOCK consumer_project TIMEOUT 600
                         PASS_REGULAR_EXPRESSION "consumer project OK")
  endforeach()
endif()
