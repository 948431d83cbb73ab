# The command line is parsed by CLI11 (header-only).
find_package(CLI11 CONFIG REQUIRED)
add_executable(stylrun main.cpp options.cpp images.cpp staged_files.cpp corpus.cpp)
target_link_libraries(stylrun PRIVATE stylc_style_runtime stylc_live nlohmann_json::nlohmann_json ZLIB::ZLIB CLI11::CLI11)
