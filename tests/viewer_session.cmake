# ctest -R ViewerGLTest: slc_viewer under Xvfb, driven by a script: small window, a few frames, every method
# once, every view, an orbit drag, freeze culling, a screenshot, a clean exit. The screenshot must exist and
# hold a non-trivial PNG.
file(REMOVE ${OUT})
set(script "set vpls 2048; frames 2; method tiled; method nocull; method reference; method splat; method clustered; bound sphere; \
view direct; view indirect; view normal; view base-colour; view roughness; view metallic; view depth; view heatmap; view rays-heatmap; view emissive; view specular; \
set glossy-receivers 1; frames 1; view specular-indirect; set receiver-roulette 1; frames 1; set receiver-roulette 0; set glossy-receivers 0; \
set min-distance 0.05; frames 1; set min-distance 0; \
view final; drag 30 -10; scroll 1; key F; frames 2; key F; set interleave 4; frames 1; screenshot ${OUT}; quit")
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" ${VIEWER} --size 256x160 --script "${script}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "slc_viewer exited with ${rc}:\n${out}\n${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "no screenshot written:\n${out}\n${err}")
endif()
file(SIZE ${OUT} bytes)
if(bytes LESS 2000)
  message(FATAL_ERROR "screenshot ${OUT} is only ${bytes} bytes")
endif()
if(err MATCHES "GL error")
  message(FATAL_ERROR "GL errors:\n${err}")
endif()
message("viewer session ok, screenshot ${bytes} bytes")
