# An outside project that takes SLC as a host would (CMakeConsumerTest): add_subdirectory(SLC_SOURCE), the
# repository (its own build type stays, only the module is configured) or modules/slc itself. Beside the
# GPU-free consumer, one host per GL loader links SLC next to its own loader: glad 1, glad 2 with global
# names (modules/glad, the very loader SLC's is made from, before its prefix), glad 2 --mx, GLEW and
# libepoxy (the last two where Debian's packages are present; GLEW only links, its glewInit is GLX-only).
cmake_minimum_required(VERSION 3.25)
project(slc_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
add_subdirectory(${SLC_SOURCE} slc)
if(NOT CMAKE_BUILD_TYPE STREQUAL "${EXPECTED_BUILD_TYPE}")
  message(FATAL_ERROR "SLC changed the host's build type to '${CMAKE_BUILD_TYPE}'")
endif()
if(TARGET slc_engine OR TARGET slc_render)
  message(FATAL_ERROR "SLC configured its engine and samples inside a host project")
endif()
# The GLSL a host's RSM pass includes, as find_package(slc) names it.
if(NOT EXISTS "${SLC_GLSL_DIR}/slc/slc_rsm_write.glsl")
  message(FATAL_ERROR "SLC_GLSL_DIR ('${SLC_GLSL_DIR}') does not name SLC's GLSL after add_subdirectory(${SLC_SOURCE})")
endif()
add_executable(slc_consumer main.cpp)
target_link_libraries(slc_consumer PRIVATE slc::slc)
if(NOT SLC_HOST_LOADERS)
  return()
endif()

set(hosts)
function(slc_host name header call)
  add_executable(${name} host_loader.cpp host_slc_first.cpp ${ARGN})
  target_compile_definitions(${name} PRIVATE "HOST_LOADER_HEADER=<${header}>" "HOST_LOAD_CALL=${call}")
  target_link_libraries(${name} PRIVATE slc::slc)
  set(hosts ${hosts} ${name} PARENT_SCOPE)
endfunction()

slc_host(host_glad1 glad/glad.h "gladLoadGL()" hosts/glad1/src/glad.c)
# The generated loaders share Khronos' khrplatform.h, kept once in modules/glad (searched after the host's
# own headers, so each host's glad header is its own).
set(khr ${SLC_REPOSITORY}/modules/glad/include)
target_include_directories(host_glad1 PRIVATE hosts/glad1/include ${khr})
slc_host(host_glad2 glad/gl.h "gladLoadGL(nullptr)" ${SLC_REPOSITORY}/modules/glad/src/gl.c)
target_include_directories(host_glad2 PRIVATE ${SLC_REPOSITORY}/modules/glad/include)
slc_host(host_glad2_mx glad/gl.h "gladLoadGLContext(nullptr, nullptr)" hosts/glad2_mx/src/gl.c)
target_include_directories(host_glad2_mx PRIVATE hosts/glad2_mx/include ${khr})
target_compile_definitions(host_glad2_mx PRIVATE HOST_GLAD_MX)  # no global gl* names: a GladGLContext

find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  pkg_check_modules(GLEW IMPORTED_TARGET glew)
endif()
if(EPOXY_FOUND)
  slc_host(host_epoxy epoxy/gl.h "epoxy_gl_version()")
  target_link_libraries(host_epoxy PRIVATE PkgConfig::EPOXY)
endif()
if(GLEW_FOUND)
  slc_host(host_glew GL/glew.h "glewInit()")
  target_link_libraries(host_glew PRIVATE PkgConfig::GLEW)
endif()
add_custom_target(slc_hosts ALL DEPENDS ${hosts})
file(WRITE ${CMAKE_BINARY_DIR}/hosts.txt "${hosts}")
