# Benchmarks behind docs/accuracy-vs-time.md (scripts/measure-accuracy.sh runs them). Each folder is
# one study: common/ is the shared harness (render at 1080p, GPU timestamps, error against the
# double-precision reference).
foreach(study common knobs fusion lic cost fit distance shadow smoothing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${study}/CMakeLists.txt)
    add_subdirectory(${study})
  endif()
endforeach()
