# slc_embed_shaders(<target> NAMESPACE <c++ namespace> FUNCTION <function name> ROOT <dir> FILES <f>...)
# Generates a C++ source that holds every listed file as a NUL-terminated char array, keyed by its path
# relative to ROOT, and adds it to <target>. The function returns a std::vector<<namespace>::ShaderSource>
# (the ShaderSource of the glkit copy compiled into <target> in that namespace).
# Shaders are therefore part of the binary: nothing is read from disk at run time.
set(SLC_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_files.cmake)

function(slc_embed_shaders target)
  cmake_parse_arguments(ARG "" "NAMESPACE;FUNCTION;ROOT" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded_shaders.cpp)
  set(rel)
  foreach(f IN LISTS ARG_FILES)
    file(RELATIVE_PATH r ${ARG_ROOT} ${f})
    list(APPEND rel ${r})
  endforeach()
  string(REPLACE ";" "|" rel_arg "${rel}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DROOT=${ARG_ROOT} "-DFILES=${rel_arg}"
            -DNAMESPACE=${ARG_NAMESPACE} -DFUNCTION=${ARG_FUNCTION} -P ${SLC_EMBED_SCRIPT}
    DEPENDS ${ARG_FILES} ${SLC_EMBED_SCRIPT}
    COMMENT "Embedding shaders into ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
