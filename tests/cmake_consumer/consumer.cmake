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
execute_process(COMMAND ${CMAKE_COMMAND} -S ${REPOSITORY}/modules/slc -B ${WORK}/module_alone -G ${GENERATOR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "modules/slc does not configure on its own:\n${out}")
endif()
message("consumer built and ran both ways; modules/slc configures on its own")
