# glkit_add_sources(<target> NAMESPACE <c++ namespace> LOADER_HEADER <header> [PUBLIC])
# Compiles a copy of glkit into <target>: its classes in <namespace>::gl (and the shader library in
# <namespace>), every GL call through <header> (a glad-style header whose gl* names are the loader's).
# PUBLIC when <target>'s own headers expose glkit types (the engine's); else PRIVATE (the module's).
function(glkit_add_sources target)
  set(GLKIT_DIR ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  cmake_parse_arguments(ARG "PUBLIC" "NAMESPACE;LOADER_HEADER" "" ${ARGN})
  set(scope PRIVATE)
  if(ARG_PUBLIC)
    set(scope PUBLIC)
  endif()
  target_sources(${target} PRIVATE ${GLKIT_DIR}/src/gl.cpp ${GLKIT_DIR}/src/shader.cpp ${GLKIT_DIR}/src/timer.cpp)
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${GLKIT_DIR}/include>)
  target_compile_definitions(${target} ${scope} "GLKIT_NAMESPACE=${ARG_NAMESPACE}"
                             "GLKIT_LOADER_HEADER=<${ARG_LOADER_HEADER}>")
endfunction()
