find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME schema.styles COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_styles.py ${CMAKE_SOURCE_DIR}/docs/style-format.schema.json ${CMAKE_SOURCE_DIR}/styles)
endif()
if(Python3_FOUND)
  # Every example style's manifest for every target against docs/manifest.schema.json.
  add_test(NAME schema.manifests COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_manifests.py
           ${CMAKE_SOURCE_DIR}/docs/manifest.schema.json $<TARGET_FILE:stylc> ${CMAKE_SOURCE_DIR}/styles)
endif()
