# An outside project that takes SLC with add_subdirectory(<repository>), as a host would (CMakeConsumerTest):
# its own build type stays, only the module is configured, and slc::slc links.
cmake_minimum_required(VERSION 3.25)
project(slc_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
add_subdirectory(${SLC_REPOSITORY} slc)
if(NOT CMAKE_BUILD_TYPE STREQUAL "${EXPECTED_BUILD_TYPE}")
  message(FATAL_ERROR "SLC changed the host's build type to '${CMAKE_BUILD_TYPE}'")
endif()
if(TARGET slc_engine OR TARGET slc_render)
  message(FATAL_ERROR "SLC configured its engine and samples inside a host project")
endif()
add_executable(slc_consumer main.cpp)
target_link_libraries(slc_consumer PRIVATE slc::slc)
