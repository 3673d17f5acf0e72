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

add_library(slc STATIC src/gl.cpp src/shader.cpp src/timer.cpp src/context.cpp)
add_library(slc::slc ALIAS slc)
target_include_directories(slc PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/glsl>)   # the shared header is included from glsl/common
target_link_libraries(slc PUBLIC slc_glad glm::glm)
target_compile_options(slc PRIVATE ${SLC_WARNINGS})
slc_embed_shaders(slc NAMESPACE slc FUNCTION moduleShaderSources ROOT ${PROJECT_SOURCE_DIR}/glsl
                  FILES ${SLC_MODULE_SHADERS})

