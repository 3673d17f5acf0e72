# slc::slc — the drop-in module. Depends on GL 4.5 and GLM only: it loads GL through a loader of its own
# (glad 2, every symbol prefixed slc_, compiled into libslc) and its own copy of glkit (slc::gl), so it
# neither needs nor meets the host's loader. One library is installed; nothing named glad or KHR.
#
# Three ways in: this repository's build; add_subdirectory(path/to/modules/slc) from any project (or
# `cmake -S modules/slc`), which needs GLM and nothing else; find_package(slc CONFIG) after an install.
# CMake 3.16 or later, as hosts often have (Ubuntu 20.04's; checked by configuring and building this folder
# alone with CMake 3.16.3); policies as of 3.25, the repository's own build.
cmake_minimum_required(VERSION 3.16...3.25)
include(${CMAKE_CURRENT_LIST_DIR}/version.cmake)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(slc VERSION ${SLC_VERSION} LANGUAGES C CXX)   # configured on its own
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
endif()
# The repository around the module: its shaders (glsl/) and the embedding helper (cmake/).
get_filename_component(SLC_REPOSITORY_DIR ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
set(SLC_GLSL_DIR ${SLC_REPOSITORY_DIR}/glsl)
# For a project that adds the module (or the repository) with add_subdirectory: the GLSL its shaders include,
# as find_package(slc) gives it (a cache entry, so it reaches every scope of the project).
set(SLC_GLSL_DIR ${SLC_GLSL_DIR} CACHE INTERNAL "SLC's GLSL: slc/slc_rsm_write.glsl and the decode functions' reference files")
if(NOT COMMAND slc_embed_shaders)
  include(${SLC_REPOSITORY_DIR}/cmake/SlcEmbedShaders.cmake)
endif()
if(NOT COMMAND slc_add_prefixed_glad)
  include(${SLC_REPOSITORY_DIR}/modules/glad/glad.cmake)
endif()
if(NOT COMMAND glkit_add_sources)
  include(${SLC_REPOSITORY_DIR}/modules/glkit/glkit.cmake)
endif()
if(NOT DEFINED SLC_WARNINGS)
  set(SLC_WARNINGS -Wall -Wextra)
endif()
if(NOT TARGET glm::glm)
  find_package(glm REQUIRED)
endif()

# glsl/common (the shared headers) and glsl/slc with its per-method folders (tiled/, clustered/, raster/).
file(GLOB_RECURSE SLC_MODULE_SHADERS CONFIGURE_DEPENDS
     ${SLC_GLSL_DIR}/common/*.glsl
     ${SLC_GLSL_DIR}/slc/*.glsl ${SLC_GLSL_DIR}/slc/*.comp
     ${SLC_GLSL_DIR}/slc/*.vert ${SLC_GLSL_DIR}/slc/*.geom ${SLC_GLSL_DIR}/slc/*.frag)
if(NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(SLC_MODULE_SHADERS ${SLC_MODULE_SHADERS} PARENT_SCOPE)
endif()

add_library(slc STATIC
    src/gl_loader.cpp src/names.cpp src/interleave.cpp src/rsm.cpp src/debug.cpp src/settings.cpp
    src/context.cpp src/context_frame.cpp src/techniques.cpp src/state_guard.cpp src/input_checks.cpp src/host_code.cpp
    src/vpl_buffers.cpp src/vpl_generator.cpp src/proxy_mesh.cpp src/filter.cpp src/temporal.cpp src/outputs.cpp
    src/method_exhaustive.cpp src/method_tiled.cpp src/method_splat.cpp src/method_clustered.cpp
    src/bvh.cpp src/visibility.cpp)
add_library(slc::slc ALIAS slc)
target_include_directories(slc PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${SLC_GLSL_DIR}>)   # the shared header is included from glsl/common
target_include_directories(slc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/testing)
# The tests' path-forcing hooks (<slc/testing.h>, compiled into libslc like every hook): never installed.
add_library(slc_testing INTERFACE)
target_include_directories(slc_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/testing)
target_link_libraries(slc_testing INTERFACE slc)
target_link_libraries(slc PUBLIC glm::glm)
target_compile_options(slc PRIVATE ${SLC_WARNINGS})
set_target_properties(slc PROPERTIES POSITION_INDEPENDENT_CODE ON)
slc_add_prefixed_glad(slc PREFIX slc_)
glkit_add_sources(slc NAMESPACE slc LOADER_HEADER slc_glad/gl.h)
# The module's inside, for its own tests only (never installed): its private headers, glkit as slc::gl and
# the prefixed loader, exactly as the module's sources see them.
add_library(slc_internals INTERFACE)
target_include_directories(slc_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src ${slc_GLAD_INCLUDE_DIR})
target_link_libraries(slc_internals INTERFACE slc slc_glkit)
slc_embed_shaders(slc NAMESPACE slc FUNCTION moduleShaderSources ROOT ${SLC_GLSL_DIR}
                  FILES ${SLC_MODULE_SHADERS})


# Installation: find_package(slc CONFIG) gives slc::slc (headers under include/, the shared GLSL header
# under include/slc-glsl/common, which <slc/shared.h> includes).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
target_include_directories(slc PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl>)
install(TARGETS slc EXPORT slcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/slc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The shared GLSL that <slc/shared.h> includes: the common headers and each method's layout header.
file(GLOB SLC_COMMON_GLSL ${SLC_GLSL_DIR}/common/*.glsl)
install(FILES ${SLC_COMMON_GLSL} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl/common)
foreach(method tiled clustered raster)
  install(FILES ${SLC_GLSL_DIR}/slc/${method}/slc_${method}_layout.glsl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl/slc/${method})
endforeach()
# What a host's decode function can use (SlcSurface, slcDefaultSurface, slcReconstructPosition, the frame
# block), for reference: the module embeds its own copies.
install(FILES ${SLC_GLSL_DIR}/slc/slc_surface.glsl ${SLC_GLSL_DIR}/slc/slc_frame.glsl ${SLC_GLSL_DIR}/slc/slc_rsm.glsl
              ${SLC_GLSL_DIR}/slc/slc_rsm_write.glsl
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl/slc)
install(EXPORT slcTargets NAMESPACE slc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake.in
     "@PACKAGE_INIT@\ninclude(CMakeFindDependencyMacro)\nfind_dependency(glm)\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/slcTargets.cmake\")\n"
     "# The GLSL a host's shaders include (slc_rsm_write.glsl, and the decode functions' reference files).\n"
     "set_and_check(SLC_GLSL_DIR \"@PACKAGE_CMAKE_INSTALL_INCLUDEDIR@/slc-glsl\")\n")
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slcConfigVersion.cmake VERSION ${SLC_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/slcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
