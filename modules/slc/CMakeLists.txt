# slc::slc — the drop-in module. Depends on GL 4.5 (through the generated glad loader) and GLM only.

# glad2 loader generated for GL 4.5 core + KHR_debug + the conservative-raster extensions; committed as
# generated code (regenerate with: glad --reproducible --api gl:core=4.5 --extensions
# GL_KHR_debug,GL_NV_conservative_raster,GL_INTEL_conservative_rasterization --out-path glad c).
add_library(slc_glad STATIC glad/src/gl.c)
target_include_directories(slc_glad PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/glad/include>)
set_target_properties(slc_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB SLC_MODULE_SHADERS CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/glsl/common/*.glsl
     ${PROJECT_SOURCE_DIR}/glsl/slc/*.glsl ${PROJECT_SOURCE_DIR}/glsl/slc/*.comp
     ${PROJECT_SOURCE_DIR}/glsl/slc/*.vert ${PROJECT_SOURCE_DIR}/glsl/slc/*.geom ${PROJECT_SOURCE_DIR}/glsl/slc/*.frag)
set(SLC_MODULE_SHADERS ${SLC_MODULE_SHADERS} PARENT_SCOPE)

add_library(slc STATIC
    src/gl.cpp src/shader.cpp src/timer.cpp src/names.cpp
    src/context.cpp src/techniques.cpp src/state_guard.cpp src/input_checks.cpp
    src/vpl_buffers.cpp src/vpl_generator.cpp src/proxy_mesh.cpp src/filter.cpp
    src/method_direct.cpp src/method_tiled.cpp src/method_splat.cpp src/method_clustered.cpp)
add_library(slc::slc ALIAS slc)
target_include_directories(slc PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/glsl>)   # the shared header is included from glsl/common
target_link_libraries(slc PUBLIC slc_glad glm::glm)
target_compile_options(slc PRIVATE ${SLC_WARNINGS})
slc_embed_shaders(slc NAMESPACE slc FUNCTION moduleShaderSources ROOT ${PROJECT_SOURCE_DIR}/glsl
                  FILES ${SLC_MODULE_SHADERS})


# Installation: find_package(slc CONFIG) gives slc::slc (headers under include/, the shared GLSL header
# under include/slc-glsl/common, which <slc/shared.h> includes).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
target_include_directories(slc PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl>)
target_include_directories(slc_glad PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS slc slc_glad EXPORT slcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/slc glad/include/glad glad/include/KHR DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/glsl/common/slc_shared.glsl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/slc-glsl/common)
install(EXPORT slcTargets NAMESPACE slc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake.in
     "@PACKAGE_INIT@\ninclude(CMakeFindDependencyMacro)\nfind_dependency(glm)\ninclude(\"\${CMAKE_CURRENT_LIST_DIR}/slcTargets.cmake\")\n")
configure_package_config_file(${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/slcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/slcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/slcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/slc)
