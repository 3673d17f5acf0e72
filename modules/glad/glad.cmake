# The glad 2 GL loader (generated code, committed as generated; regenerate with glad 2.0.8:
#   glad --reproducible --api gl:core=4.5 --extensions GL_KHR_debug,GL_NV_conservative_raster,
#        GL_INTEL_conservative_rasterization --out-path modules/glad c).
#
# slc_add_glad_library(<target>) makes a static library of it with glad's own C names (glad_gl*, gladLoadGL,
# GLAD_GL_*): the engine uses it so, like any glad-based host.
#
# slc_add_prefixed_glad(<target> PREFIX <prefix>) compiles it into an existing <target>, its sources
# rewritten at configure time so that every glad identifier starts with the prefix instead
# (glad_glCreateBuffers → <prefix>glad_glCreateBuffers, gladLoadGL → <prefix>gladLoadGL, GLAD_GL_VERSION_4_5
# → <PREFIX>GLAD_GL_VERSION_4_5, <glad/gl.h> → <<prefix>glad/gl.h>, a private include directory of
# <target>): the module's loader then shares no symbol with any host's glad (1, 2, or 2 --mx) or other
# loader. Hidden visibility would not do it, since a static archive's symbols stay global to whatever links it.
# This file's folder, taken when it is included (CMAKE_CURRENT_FUNCTION_LIST_DIR would need CMake 3.17).
set(SLC_GLAD_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "modules/glad")  # seen from every directory
function(slc_add_glad_library target)
  set(SLC_GLAD_DIR ${SLC_GLAD_CMAKE_DIR})
  add_library(${target} STATIC ${SLC_GLAD_DIR}/src/gl.c)
  target_include_directories(${target} PUBLIC ${SLC_GLAD_DIR}/include)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

function(slc_add_prefixed_glad target)
  cmake_parse_arguments(ARG "" "PREFIX" "" ${ARGN})
  set(SLC_GLAD_DIR ${SLC_GLAD_CMAKE_DIR})
  string(TOUPPER ${ARG_PREFIX} upper)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_PREFIX}glad)
  foreach(file include/glad/gl.h src/gl.c)
    file(READ ${SLC_GLAD_DIR}/${file} text)
    # Identifiers only: one that starts with glad or GLAD_GL_, not inside a longer name.
    string(REGEX REPLACE "(^|[^A-Za-z0-9_])glad" "\\1${ARG_PREFIX}glad" text "${text}")
    string(REGEX REPLACE "(^|[^A-Za-z0-9_])GLAD_GL_" "\\1${upper}GLAD_GL_" text "${text}")
    string(REPLACE "include/glad/" "include/${ARG_PREFIX}glad/" renamed ${file})
    # Rewritten only when the text changed (configure_file compares), so the library rebuilds only then;
    # file(CONFIGURE) would do it in one step from CMake 3.18.
    file(WRITE ${out}/${renamed}.in "${text}")
    configure_file(${out}/${renamed}.in ${out}/${renamed} COPYONLY)
  endforeach()
  configure_file(${SLC_GLAD_DIR}/include/KHR/khrplatform.h ${out}/include/KHR/khrplatform.h COPYONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${SLC_GLAD_DIR}/include/glad/gl.h ${SLC_GLAD_DIR}/src/gl.c)
  target_sources(${target} PRIVATE ${out}/src/gl.c)
  target_include_directories(${target} PRIVATE ${out}/include)
  set(${target}_GLAD_INCLUDE_DIR ${out}/include PARENT_SCOPE)
endfunction()
