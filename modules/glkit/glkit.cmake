# glkit_add_sources(<target> NAMESPACE <c++ namespace> LOADER_HEADER <header> [PUBLIC])
# Compiles a copy of glkit into <target>: its classes in <namespace>::gl (and the shader library in
# <namespace>), every GL call through <header> (a glad-style header whose gl* names are the loader's).
# The copy's include directory and definitions are the INTERFACE target <target>_glkit, which anything
# else compiled against that copy links (the module's own tests do). PUBLIC when <target>'s headers expose
# glkit types (the engine's); else build-tree only (the module's, whose installed headers never do).
# This file's folder, taken when it is included (CMAKE_CURRENT_FUNCTION_LIST_DIR would need CMake 3.17).
set(GLKIT_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "modules/glkit")  # seen from every directory
function(glkit_add_sources target)
  cmake_parse_arguments(ARG "PUBLIC" "NAMESPACE;LOADER_HEADER" "" ${ARGN})
  set(GLKIT_DIR ${GLKIT_CMAKE_DIR})
  add_library(${target}_glkit INTERFACE)
  target_include_directories(${target}_glkit INTERFACE ${GLKIT_DIR}/include)
  target_compile_definitions(${target}_glkit INTERFACE "GLKIT_NAMESPACE=${ARG_NAMESPACE}"
                             "GLKIT_LOADER_HEADER=<${ARG_LOADER_HEADER}>")
  target_sources(${target} PRIVATE ${GLKIT_DIR}/src/gl.cpp ${GLKIT_DIR}/src/shader.cpp ${GLKIT_DIR}/src/timer.cpp)
  if(ARG_PUBLIC)
    target_link_libraries(${target} PUBLIC ${target}_glkit)
  else()
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:${target}_glkit>)
  endif()
endfunction()
