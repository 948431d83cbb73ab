# The command line is parsed by CLI11 (header-only).
find_package(CLI11 CONFIG REQUIRED)
add_executable(stylrun main.cpp options.cpp images.cpp staged_files.cpp corpus.cpp scene_file.cpp scene_run.cpp)
# The scene file is read by the compiler's located, bounded YAML reader (its syntax tree and
# diagnostics), not a second one: a private header of the compiler's, no change to it.
target_include_directories(stylrun PRIVATE ${PROJECT_SOURCE_DIR}/compiler/src)
target_link_libraries(stylrun PRIVATE stylc_style_runtime stylc_live nlohmann_json::nlohmann_json ZLIB::ZLIB CLI11::CLI11)
