# slc_engine — the small deferred renderer that hosts the module (contexts, scenes, passes, image files).
find_package(OpenEXR REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET GLOBAL glfw3)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_package(TinyGLTF REQUIRED)

file(GLOB SLC_ENGINE_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/engine/*)
set(SLC_ENGINE_SHADERS ${SLC_ENGINE_SHADERS} PARENT_SCOPE)

add_library(slc_engine STATIC
    gl/context.cpp
    scene/procedural.cpp
    scene/gltf.cpp
    render/renderer.cpp
    render/heatmap.cpp
    io/image_io.cpp
    io/atomic_file.cpp)
target_include_directories(slc_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${STB_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/glsl)  # engine_shared.h includes engine/engine_shared.glsl
target_link_libraries(slc_engine PUBLIC slc::slc PRIVATE PkgConfig::EGL PkgConfig::OSMESA PkgConfig::GLFW
                      OpenEXR::OpenEXR ${STB_LIBRARY} TinyGLTF::TinyGLTF)
target_compile_options(slc_engine PRIVATE ${SLC_WARNINGS})
slc_embed_shaders(slc_engine NAMESPACE engine FUNCTION engineShaderSources ROOT ${PROJECT_SOURCE_DIR}/glsl
                  FILES ${SLC_ENGINE_SHADERS})
