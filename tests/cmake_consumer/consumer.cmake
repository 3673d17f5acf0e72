# ctest -R CMakeConsumerTest: configures, builds and runs tests/cmake_consumer against this repository, and
# configures modules/slc on its own. -DREPOSITORY=... -DWORK=<scratch dir> -DGENERATOR=...
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${REPOSITORY}/tests/cmake_consumer -B ${WORK}/consumer -G ${GENERATOR}
                        -DSLC_REPOSITORY=${REPOSITORY} "-DEXPECTED_BUILD_TYPE="
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer does not configure:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/consumer --target slc_consumer --parallel 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer does not build:\n${out}")
endif()
execute_process(COMMAND ${WORK}/consumer/slc_consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer fails:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${REPOSITORY}/modules/slc -B ${WORK}/module_alone -G ${GENERATOR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "modules/slc does not configure on its own:\n${out}")
endif()
message("consumer built and ran; modules/slc configures on its own")
