# The glTF loader's libFuzzer target (clang only): the loader's own sources, instrumented with
# -fsanitize=fuzzer,address,undefined; tinygltf is Debian's shared library (not instrumented).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SLC_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is part of clang")
endif()
find_package(TinyGLTF REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
add_executable(slc_gltf_fuzzer gltf_fuzzer.cpp
    ${PROJECT_SOURCE_DIR}/engine/scene/gltf.cpp
    ${PROJECT_SOURCE_DIR}/engine/scene/gltf_document.cpp
    ${PROJECT_SOURCE_DIR}/engine/scene/procedural.cpp
    ${PROJECT_SOURCE_DIR}/modules/slc/src/names.cpp)   # the scene's slc::VplKinds and the enum names (GL-free)
target_include_directories(slc_gltf_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}/modules/slc/include
                                                   ${PROJECT_SOURCE_DIR}/glsl ${STB_INCLUDE_DIR})
target_link_libraries(slc_gltf_fuzzer PRIVATE TinyGLTF::TinyGLTF ${STB_LIBRARY} glm::glm)
target_compile_options(slc_gltf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                                               -fno-omit-frame-pointer -g)
target_link_options(slc_gltf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
