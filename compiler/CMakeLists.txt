# The compiler library, one folder per stage (read, resolve, lower, transforms, analysis, passes,
# bake, emit, backend, manifest), edits of a style's text for editors (edit), and the stylc command
# line over it.

set(STYLC_TEMPLATE_DIR ${CMAKE_SOURCE_DIR}/templates)
file(GLOB_RECURSE STYLC_TEMPLATE_FILES CONFIGURE_DEPENDS ${STYLC_TEMPLATE_DIR}/*.glsl)
set(STYLC_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_templates.cpp)
add_custom_command(
  OUTPUT ${STYLC_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE_DIR=${STYLC_TEMPLATE_DIR} -DOUTPUT=${STYLC_EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${STYLC_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_templates.cmake
  COMMENT "Embedding templates/")

add_library(stylc_compiler STATIC
  src/diag/source.cpp
  src/diag/diagnostics.cpp
  src/diag/suggest.cpp
  src/diag/utf8.cpp
  src/reader/yaml_reader.cpp
  src/edit/text_extent.cpp
  src/edit/style_edit.cpp
  src/edit/style_outline.cpp
  src/expr/expr_parser.cpp
  src/resolve/values.cpp
  src/resolve/resolver.cpp
  src/resolve/resolve_lights.cpp
  src/resolve/resolve_quality.cpp
  src/resolve/resolve_maps.cpp
  src/resolve/resolve_noise.cpp
  src/resolve/resolve_behavior.cpp
  src/resolve/resolve_layers.cpp
  src/image/exr_header.cpp
  src/image/image_file.cpp
  src/image/image_io.cpp
  src/image/png_io.cpp
  src/bake/map_baker.cpp
  src/bake/atlas.cpp
  src/ops/op_table.cpp
  src/ir/ir.cpp
  src/ir/ir_parse.cpp
  src/lower/lower.cpp
  src/analysis/requirements.cpp
  src/passes/partition.cpp
  src/passes/screen_pass_kinds.cpp
  src/passes/lic_passes.cpp
  src/passes/distance_passes.cpp
  src/passes/shadow_passes.cpp
  src/passes/std140.cpp
  src/passes/resources.cpp
  src/passes/pass_graph.cpp
  src/passes/forward_inputs.cpp
  src/passes/varyings.cpp
  src/transforms/map_table.cpp
  src/transforms/fold_constants.cpp
  src/transforms/remove_identity_maps.cpp
  src/transforms/eliminate_common_subexpressions.cpp
  src/transforms/eliminate_dead_code.cpp
  src/transforms/optimize.cpp
  src/emit/template_library.cpp
  src/emit/glsl_writer.cpp
  src/emit/lic_writer.cpp
  src/emit/distance_writer.cpp
  src/emit/pass_writer.cpp
  src/emit/shadow_writer.cpp
  src/emit/surface_writer.cpp
  src/backend/spirv.cpp
  src/backend/cross_compile.cpp
  src/backend/glsl_target.cpp
  src/backend/spirv_target.cpp
  src/backend/glsl330_target.cpp
  src/backend/essl300_target.cpp
  src/backend/hlsl_target.cpp
  src/backend/msl_target.cpp
  src/backend/godot_dialect.cpp
  src/backend/godot_target.cpp
  src/backend/targets.cpp
  src/noise/solid_noise.cpp
  src/noise/zoom_noise.cpp
  src/lic/lic_kernel.cpp
  src/distance/jump_flood.cpp
  src/shadow/shadow_matrix.cpp
  src/manifest/manifest_writer.cpp
  src/driver/compiler.cpp
  src/driver/output.cpp
  ${STYLC_EMBEDDED})
# Only include/ is public: everything outside compiler/ sees the API of artifacts (stylc/*.h).
target_include_directories(stylc_compiler PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                          PRIVATE src)
# A mutant build says so in every --version and generated header.
if(STYLC_MUTANTS)
  target_compile_definitions(stylc_compiler PUBLIC STYLC_VERSION="${PROJECT_VERSION}-mutants")
else()
  target_compile_definitions(stylc_compiler PUBLIC STYLC_VERSION="${PROJECT_VERSION}")
endif()
target_link_libraries(stylc_compiler
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json PNG::PNG ${CMAKE_DL_LIBS}
          glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-opt SPIRV-Tools
          # By its plain library name, so the exported package needs no pkg-config target.
          ${SPIRV_CROSS_C_LIBRARIES})
target_include_directories(stylc_compiler PRIVATE ${SPIRV_CROSS_C_INCLUDE_DIRS})
set_target_properties(stylc_compiler PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Debian's glslang is built without RTTI: UBSan's vptr check needs the typeinfo of glslang's
# classes and the sanitized build (STYLC_SANITIZE, the fuzz build) would not link. The rest of
# UBSan stays on for this file too.
if(STYLC_SANITIZE)
  set_source_files_properties(src/backend/spirv.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

# The image module: every image format but PNG, through OpenImageIO, loaded with dlopen only by a
# process that reads or writes such a file (src/image/image_io.cpp), so OpenImageIO's ~250
# libraries stay out of every other stylc and stylrun process.
add_library(stylc_image MODULE src/image/oiio_module.cpp)
target_link_libraries(stylc_image PRIVATE PkgConfig::OIIO)
set_target_properties(stylc_image PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/stylc
                                             CXX_VISIBILITY_PRESET hidden)
# An install is found relative to the executable (BINDIR to LIBDIR/stylc), so a relocated
# prefix (cmake --install --prefix) still finds its module.
file(RELATIVE_PATH STYLC_MODULE_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/stylc)
set_source_files_properties(src/image/image_io.cpp PROPERTIES COMPILE_DEFINITIONS
  "STYLC_IMAGE_MODULE_BUILD_PATH=\"$<TARGET_FILE:stylc_image>\";STYLC_IMAGE_MODULE_INSTALL_PATH=\"${CMAKE_INSTALL_FULL_LIBDIR}/stylc/libstylc_image.so\";STYLC_IMAGE_MODULE_FROM_BINDIR=\"${STYLC_MODULE_FROM_BINDIR}\"")
add_dependencies(stylc_compiler stylc_image)

# The mutant build (make mutants, docs/independent-checks.md): the deliberate faults of
# src/mutants/ compiled in, each switched on by STYLC_MUTANT=NAME. Test only: never installed.
if(STYLC_MUTANTS)
  target_sources(stylc_compiler PRIVATE src/mutants/mutants.cpp)
  target_compile_definitions(stylc_compiler PRIVATE STYLC_MUTANTS)
  add_executable(stylc_mutants src/mutants/list_mutants.cpp src/mutants/mutants.cpp)
  target_include_directories(stylc_mutants PRIVATE src)
  target_compile_definitions(stylc_mutants PRIVATE STYLC_MUTANTS)
endif()

add_executable(stylc cli/main.cpp)
target_link_libraries(stylc PRIVATE stylc_compiler)
# The command line is part of compiler/: it shares the suggestion helper with the resolver.
target_include_directories(stylc PRIVATE src)

# The CMake package (docs/build-systems.md): stylc, the compiler library and its headers, the image
# module, and stylcConfig.cmake with stylc_add_style().
set_target_properties(stylc_compiler PROPERTIES EXPORT_NAME compiler)
# Two export sets, so that a project without C or C++ (an asset-only project(NAME NONE), where
# the library's dependencies cannot be found: FindThreads needs a language) imports the tool only.
install(TARGETS stylc EXPORT stylcToolTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS stylc_compiler EXPORT stylcCompilerTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS stylc_image LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stylc)
install(DIRECTORY include/stylc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(STYLC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stylc)
install(EXPORT stylcToolTargets NAMESPACE stylc:: DESTINATION ${STYLC_CMAKE_DIR})
install(EXPORT stylcCompilerTargets NAMESPACE stylc:: DESTINATION ${STYLC_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/stylcConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/stylcConfig.cmake INSTALL_DESTINATION ${STYLC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stylcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stylcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/stylcConfigVersion.cmake
              ${CMAKE_SOURCE_DIR}/cmake/stylc_add_style.cmake
        DESTINATION ${STYLC_CMAKE_DIR})

add_subdirectory(tests)
