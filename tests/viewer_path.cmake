# ctest -R ViewerGLTest.RecordsAndReplaysAPath: slc_viewer under Xvfb records the camera it flies (an orbit
# drag and a scroll over four frames, the last one screenshot), writes the path, is dragged elsewhere, and
# plays the path back with a screenshot of its last frame. Accumulation is off so that a frame depends on
# its camera alone: the two screenshots must be the same bytes, and the path file must hold the frames.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(script "set vpls 2048; set accumulate 0; frames 2; record; drag 40 -12; scroll 1; frames 2; screenshot ${OUT}/recorded.png; \
stop ${OUT}/path.json; drag -90 20; frames 1; play ${OUT}/path.json; screenshot ${OUT}/played.png; quit")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" ${VIEWER} --size 160x120 --script "${script}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "slc_viewer exited with ${rc}:\n${out}\n${err}")
endif()
foreach(file recorded.png played.png path.json)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "no ${file} written:\n${out}\n${err}")
  endif()
endforeach()
file(READ ${OUT}/path.json path)
string(JSON frames GET "${path}" frames)
string(JSON keys LENGTH "${path}" keys)
if(NOT frames EQUAL keys OR frames LESS 4)
  message(FATAL_ERROR "the path holds ${keys} keys for ${frames} frames; expected one per recorded frame, at least 4:\n${path}")
endif()
string(JSON camera GET "${path}" keys 0 camera)
file(SHA256 ${OUT}/recorded.png recorded)
file(SHA256 ${OUT}/played.png played)
if(NOT recorded STREQUAL played)
  message(FATAL_ERROR "the played-back frame differs from the recorded one (path ${path}):\n${err}")
endif()
if(err MATCHES "GL error")
  message(FATAL_ERROR "GL errors:\n${err}")
endif()
message("viewer path ok: ${frames} frames recorded and replayed, first camera ${camera}")
