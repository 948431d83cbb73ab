# The op checklist (docs/compiler.md, "Adding an op"): each row of the op table against every
# place that must know it. One ctest entry: the whole run takes about a second.
add_executable(stylc_op_checklist_tests op_checklist_test.cpp op_spellings.cpp)
target_link_libraries(stylc_op_checklist_tests PRIVATE stylc_reference stylc_independent nlohmann_json::nlohmann_json
                                                       GTest::gtest_main)
target_include_directories(stylc_op_checklist_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/independent)
target_compile_definitions(stylc_op_checklist_tests PRIVATE STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                           STYLC_OP_SPELLINGS_DIR="${CMAKE_CURRENT_BINARY_DIR}/spellings")
# The generator and stylfit are built with the runtime only; without it their rows are not checked.
if(TARGET stylegen)
  target_link_libraries(stylc_op_checklist_tests PRIVATE stylegen)
  target_compile_definitions(stylc_op_checklist_tests PRIVATE STYLC_OPS_WITH_STYLEGEN)
endif()
if(TARGET stylc_fit)
  target_link_libraries(stylc_op_checklist_tests PRIVATE stylc_fit)
  target_compile_definitions(stylc_op_checklist_tests PRIVATE STYLC_OPS_WITH_FIT)
endif()
add_test(NAME compiler.op_checklist COMMAND stylc_op_checklist_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# It writes each op's style into spellings/; the schema must accept every one.
set_tests_properties(compiler.op_checklist PROPERTIES FIXTURES_SETUP op_spellings)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME schema.op_spellings
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/schema/validate_styles.py
                   ${CMAKE_SOURCE_DIR}/docs/style-format.schema.json ${CMAKE_CURRENT_BINARY_DIR}/spellings)
  set_tests_properties(schema.op_spellings PROPERTIES FIXTURES_REQUIRED op_spellings)
endif()
