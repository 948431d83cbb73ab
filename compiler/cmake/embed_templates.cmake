# Writes OUTPUT, a C++ file holding every template under TEMPLATE_DIR, so stylc needs no files
# at run time while the snippets stay ordinary .glsl files in templates/.
file(GLOB_RECURSE files RELATIVE "${TEMPLATE_DIR}" "${TEMPLATE_DIR}/*.glsl")
list(SORT files)
set(arrays "")
set(entries "")
set(i 0)
foreach(f IN LISTS files)
  file(READ "${TEMPLATE_DIR}/${f}" content HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," content "${content}")
  string(APPEND arrays "const char t${i}[] = {${content} 0};\n")
  string(APPEND entries "      {\"${f}\", std::string_view(t${i}, sizeof(t${i}) - 1)},\n")
  math(EXPR i "${i} + 1")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from templates/ by compiler/cmake/embed_templates.cmake. Do not edit.
#include \"emit/template_library.h\"

namespace stylc {
namespace {
${arrays}}  // namespace

const std::vector<std::pair<std::string_view, std::string_view>>& embedded_templates() {
  static const std::vector<std::pair<std::string_view, std::string_view>> files = {
${entries}  };
  return files;
}

}  // namespace stylc
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
