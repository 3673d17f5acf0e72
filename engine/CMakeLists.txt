# slc_engine — the small deferred renderer that hosts the module (contexts, scenes, passes, image files).
find_package(OpenEXR REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET GLOBAL glfw3)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_package(TinyGLTF REQUIRED)

# The engine's shaders and its copies of what the module installs for hosts' shaders (the shared header,
# the RSM writer).
file(GLOB SLC_ENGINE_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/engine/* ${PROJECT_SOURCE_DIR}/glsl/common/*.glsl
     ${PROJECT_SOURCE_DIR}/glsl/slc/slc_rsm_write.glsl)
set(SLC_ENGINE_SHADERS ${SLC_ENGINE_SHADERS} PARENT_SCOPE)

# The contexts and the engine's own loader (glad 2 with glad's names): GL-free headers, so the module's
# tests borrow them without the engine's glkit copy.
slc_add_glad_library(slc_engine_glad)
add_library(slc_engine_context STATIC gl/context.cpp)
target_include_directories(slc_engine_context PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slc_engine_context PUBLIC slc_engine_glad PRIVATE PkgConfig::EGL PkgConfig::GLFW ${CMAKE_DL_LIBS})
# OSMesa: its header only; context.cpp opens libOSMesa at run time (dlopen), so binaries start without it.
target_include_directories(slc_engine_context PRIVATE ${OSMESA_INCLUDE_DIRS})
target_compile_options(slc_engine_context PRIVATE ${SLC_WARNINGS})

add_library(slc_engine STATIC
    gl/loader.cpp
    scene/procedural.cpp
    scene/gltf.cpp
    render/renderer.cpp
    render/alpha_occlusion.cpp
    render/heatmap.cpp
    io/image_io.cpp
    scene/gltf_document.cpp
    io/output_files.cpp)
target_include_directories(slc_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${STB_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/glsl)  # engine_shared.h includes engine/engine_shared.glsl
target_link_libraries(slc_engine PUBLIC slc::slc slc_engine_context PRIVATE OpenEXR::OpenEXR ${STB_LIBRARY}
                      TinyGLTF::TinyGLTF)
target_compile_options(slc_engine PRIVATE ${SLC_WARNINGS})
# The engine's glkit copy (engine::gl, engine::ShaderLibrary) over the engine's loader: a host's own tools,
# never the module's.
glkit_add_sources(slc_engine NAMESPACE engine LOADER_HEADER glad/gl.h PUBLIC)
slc_embed_shaders(slc_engine NAMESPACE engine FUNCTION engineShaderSources ROOT ${PROJECT_SOURCE_DIR}/glsl
                  FILES ${SLC_ENGINE_SHADERS})
