# stylc_add_style(<name> STYLES <files>... [TARGETS <target>...] [OUTPUT_DIR <dir>]
#                 [OPTIONS <stylc flags>...])
#
# Defines the custom target <name> (built by default) compiling each style for each target
# (default: glsl) into OUTPUT_DIR (default: ${CMAKE_CURRENT_BINARY_DIR}/<name>), or into
# OUTPUT_DIR/<target> when several targets are given. One custom command per style and target,
# each with the depfile stylc writes (-MD), so Ninja and Make rebuild exactly the styles whose
# file or images changed. The outputs of a style STEM are STEM<ext> and STEM.json (plus
# STEM.atlas.png and the LIC passes' STEM.<pass><ext> when the style has them).
# Needs CMake 3.20 (DEPFILE with Makefiles).
cmake_minimum_required(VERSION 3.20)

# Target name -> file extension, from the compiler itself (stylc --targets).
function(_stylc_target_extension target out)
  # Once per configure (a global property, not the cache: a newer stylc may bring new targets).
  get_property(_STYLC_TARGETS GLOBAL PROPERTY _STYLC_TARGETS)
  if(NOT _STYLC_TARGETS)
    get_target_property(stylc_exe stylc::stylc LOCATION)
    execute_process(COMMAND "${stylc_exe}" --targets OUTPUT_VARIABLE text RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "stylc_add_style: 'stylc --targets' failed")
    endif()
    string(STRIP "${text}" text)
    string(REPLACE "\n" ";" lines "${text}")
    set(_STYLC_TARGETS "${lines}")
    set_property(GLOBAL PROPERTY _STYLC_TARGETS "${lines}")
  endif()
  foreach(line IN LISTS _STYLC_TARGETS)
    string(REPLACE " " ";" fields "${line}")
    list(GET fields 0 name)
    if(name STREQUAL target)
      list(GET fields 1 ext)
      set(${out} "${ext}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "stylc_add_style: unknown target '${target}' (stylc --targets lists them)")
endfunction()

function(stylc_add_style name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "OUTPUT_DIR" "STYLES;TARGETS;OPTIONS")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "stylc_add_style: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_STYLES)
    message(FATAL_ERROR "stylc_add_style(${name}): STYLES is empty")
  endif()
  if(NOT ARG_TARGETS)
    set(ARG_TARGETS glsl)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${name}")
  endif()
  get_filename_component(out_root "${ARG_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  list(LENGTH ARG_TARGETS target_count)
  set(outputs "")
  foreach(target IN LISTS ARG_TARGETS)
    _stylc_target_extension("${target}" ext)
    set(dir "${out_root}")
    if(target_count GREATER 1)
      set(dir "${out_root}/${target}")
    endif()
    file(MAKE_DIRECTORY "${dir}")
    foreach(style IN LISTS ARG_STYLES)
      get_filename_component(source "${style}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
      get_filename_component(stem "${style}" NAME_WLE)  # as stylc names it: toon.v2.yaml -> toon.v2
      set(shader "${dir}/${stem}${ext}")
      add_custom_command(
        OUTPUT "${shader}" "${dir}/${stem}.json"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${dir}"
        COMMAND stylc::stylc "${source}" --target "${target}" -o "${shader}" -MF "${shader}.d" -MT "${shader}"
                ${ARG_OPTIONS}
        DEPENDS "${source}" stylc::stylc
        DEPFILE "${shader}.d"
        COMMENT "stylc ${style} (${target})"
        VERBATIM)
      list(APPEND outputs "${shader}" "${dir}/${stem}.json")
    endforeach()
  endforeach()
  add_custom_target(${name} ALL DEPENDS ${outputs})
endfunction()
