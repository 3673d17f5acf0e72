# ctest -R CMakeConsumerTest: configures, builds and runs tests/cmake_consumer against this repository, and
# configures modules/slc on its own. -DREPOSITORY=... -DWORK=<scratch dir> -DGENERATOR=...
file(REMOVE_RECURSE ${WORK})
# add_subdirectory(<repository>) with every host loader; add_subdirectory(modules/slc) with the consumer alone.
foreach(variant repository module)
  if(variant STREQUAL "repository")
    set(args -DSLC_SOURCE=${REPOSITORY} -DSLC_HOST_LOADERS=ON)
  else()
    set(args -DSLC_SOURCE=${REPOSITORY}/modules/slc -DSLC_HOST_LOADERS=OFF)
  endif()
  set(dir ${WORK}/consumer_${variant})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${REPOSITORY}/tests/cmake_consumer -B ${dir} -G ${GENERATOR}
                          -DSLC_REPOSITORY=${REPOSITORY} "-DEXPECTED_BUILD_TYPE=" ${args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the consumer (${variant}) does not configure:\n${out}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${dir} --parallel 2
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the consumer (${variant}) does not build (a host loader that clashes fails here):\n${out}")
  endif()
  execute_process(COMMAND ${dir}/slc_consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the consumer (${variant}) fails:\n${out}")
  endif()
endforeach()
file(READ ${WORK}/consumer_repository/hosts.txt hosts)
message("hosts linked beside SLC: ${hosts}")
# modules/slc alone, traced: the only package it looks for is GLM (it needs no GL library either: the
# module loads GL through the host's get-proc function).
execute_process(COMMAND ${CMAKE_COMMAND} -S ${REPOSITORY}/modules/slc -B ${WORK}/module_alone -G ${GENERATOR}
                        --trace-expand --trace-redirect=${WORK}/module_alone_trace.txt
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "modules/slc does not configure on its own:\n${out}")
endif()
file(STRINGS ${WORK}/module_alone_trace.txt calls REGEX "${REPOSITORY}/modules/[^(]*\\([0-9]+\\): *(find_package|pkg_check_modules|find_library)\\(")
foreach(call IN LISTS calls)
  if(NOT call MATCHES "find_package\\(glm ")
    message(FATAL_ERROR "modules/slc looks for more than GLM: ${call}")
  endif()
endforeach()
if(NOT calls)
  message(FATAL_ERROR "the trace of modules/slc shows no find_package(glm): the check is broken")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/module_alone --parallel 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "modules/slc configured on its own does not build:\n${out}")
endif()
message("consumer built and ran both ways; modules/slc configures (looking for GLM only) and builds on its own")
