# `stylrun --serve`: the live page (docs/live.md). The HTTP server is cpp-httplib (Debian's
# libcpp-httplib-dev); the page's files are compiled into the binary.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
set(page_sources ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html ${CMAKE_CURRENT_SOURCE_DIR}/page/live.js
                 ${CMAKE_CURRENT_SOURCE_DIR}/page/edit.js ${CMAKE_CURRENT_SOURCE_DIR}/page/paint.js)
set(page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/page_files.h)
add_custom_command(
  OUTPUT ${page_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${page_header} "-DFILES=${page_sources}" "-DNAMES=kIndexHtml;kLiveJs;kEditJs;kPaintJs"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the live page"
  VERBATIM)
add_library(stylc_live STATIC src/live_server.cpp src/style_file_edits.cpp src/style_file_replace.cpp src/page_fit.cpp
            src/child_process.cpp src/signal_cleanup.cpp src/http_connections.cpp src/request_guard.cpp
            ${page_header})
target_include_directories(stylc_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# zlib deflates the page's frames (its DecompressionStream inflates them).
find_package(ZLIB REQUIRED)
target_link_libraries(stylc_live PUBLIC stylc_style_runtime PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json ZLIB::ZLIB)

add_executable(stylc_live_tests tests/live_server_test.cpp tests/live_server_hostile_test.cpp)
target_link_libraries(stylc_live_tests PRIVATE stylc_style_runtime PkgConfig::HTTPLIB nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(stylc_live_tests PRIVATE STYLRUN_BIN="$<TARGET_FILE:stylrun>" STYLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The page's painting runs stylfit (fit/), built beside stylrun.
add_dependencies(stylc_live_tests stylrun stylfit)
add_test(NAME live.Server COMMAND stylc_live_tests)
set_tests_properties(live.Server PROPERTIES TIMEOUT 300)

# The page in headless Chromium, driven by playwright-core from examples/three's lockfile
# (scripts/install-deps.sh installs it).
find_program(NODE node)
find_program(CHROMIUM chromium)
if(NODE AND CHROMIUM)
  add_test(NAME live.Page COMMAND ${NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/page_test.mjs)
  set_tests_properties(live.Page PROPERTIES TIMEOUT 240
                       ENVIRONMENT "STYLRUN=$<TARGET_FILE:stylrun>;STYLC_SOURCE_DIR=${CMAKE_SOURCE_DIR};CHROMIUM=${CHROMIUM}")
else()
  message(STATUS "runtime/serve: no node or chromium: the live page's browser test is not run")
endif()
