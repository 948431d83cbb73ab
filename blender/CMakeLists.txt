# The Blender add-on (blender/stylc_render, docs/blender.md): headless F12 renders in Blender
# (EGL, Mesa llvmpipe) compared with stylrun on a shared mesh, and the live-editing behaviour.
# One Blender process per test, 256x256 images; HOME and TMPDIR in a scratch folder of the build.
# Skipped, with a message, where blender is missing (scripts/install-deps.sh installs it).
if(NOT STYLC_WITH_RUNTIME)
  message(STATUS "blender: no runtime (stylrun): the Blender add-on tests are not run")
  return()
endif()
find_program(BLENDER blender)
if(NOT BLENDER)
  message(STATUS "blender: no blender: the Blender add-on tests are not run")
  return()
endif()
set(meshes ${CMAKE_SOURCE_DIR}/../shared/meshes)
if(NOT EXISTS ${meshes}/suzanne.gltf)
  message(STATUS "blender: no ${meshes}/suzanne.gltf (the shared meshes): the Blender add-on tests are not run")
  return()
endif()
set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
function(blender_test name script)
  add_test(NAME blender.${name}
           COMMAND ${CMAKE_COMMAND} -E env HOME=${scratch}/${name} TMPDIR=${scratch}/${name}
                   ${BLENDER} -b --factory-startup --python-exit-code 1 --python ${CMAKE_CURRENT_SOURCE_DIR}/tests/${script}
                   -- ${CMAKE_SOURCE_DIR} $<TARGET_FILE:stylc> $<TARGET_FILE:stylrun> ${meshes}/suzanne.gltf
                   ${scratch}/${name}/out ${ARGN})
  set_tests_properties(blender.${name} PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED blender_scratch)
endfunction()
# The scratch folders, made before the tests (HOME and TMPDIR must exist).
add_test(NAME blender.scratch COMMAND ${CMAKE_COMMAND} -E
         make_directory ${scratch}/styles/out ${scratch}/live/out ${scratch}/refusals/out ${scratch}/scene/out
         ${scratch}/package ${scratch}/viewport)
set_tests_properties(blender.scratch PROPERTIES FIXTURES_SETUP blender_scratch)
# Toon, edge-light (stencil curvature), gooch, translucent (back faces), woven (LIC), glow,
# ink-outline and sculptural-light (distance passes, glow beyond the silhouette); edge-light
# again at 320x192 (the aspect ratio in the projection and the view uniform).
blender_test(styles compare_styles.py toon edge-light gooch translucent woven glow ink-outline sculptural-light
             edge-light@320x192)
# Edits on disk (the style, an image it reads, a save during a compile), a broken style, animation.
blender_test(live live_styles.py)
# What is refused, each with its message (docs/blender.md, "What is refused").
blender_test(refusals refusals.py)
# Sun lamps, several objects, the views, half-resolution passes, colour management.
blender_test(scene scene_features.py)
# The installable zip (scripts/package-blender-addon.sh) installs, enables and disables.
add_test(NAME blender.package
         COMMAND sh -c "\"$0\" \"$1\" && HOME=\"$2\" TMPDIR=\"$2\" \"$3\" -b --factory-startup --python-exit-code 1 --python \"$4\" -- \"$1\" \"$5\""
                 ${CMAKE_SOURCE_DIR}/scripts/package-blender-addon.sh ${scratch}/package/stylc_render.zip ${scratch}/package
                 ${BLENDER} ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_zip.py $<TARGET_FILE:stylc>)
set_tests_properties(blender.package PROPERTIES TIMEOUT 60 FIXTURES_REQUIRED blender_scratch)
# The viewport in Rendered mode needs a window: Blender under xvfb-run (tests/run_viewport.sh).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME blender.viewport
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_viewport.sh ${BLENDER} ${XVFB_RUN} ${scratch}/viewport
                   ${CMAKE_SOURCE_DIR} $<TARGET_FILE:stylc> $<TARGET_FILE:stylrun> ${meshes}/suzanne.gltf)
  set_tests_properties(blender.viewport PROPERTIES TIMEOUT 90 FIXTURES_REQUIRED blender_scratch)
else()
  message(STATUS "blender: no xvfb-run: the viewport test is not run")
endif()
