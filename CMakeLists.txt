# SLC: stochastic light culling for VPLs on GGX microsurfaces (OpenGL 4.5).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/modules/slc/version.cmake)
project(slc VERSION ${SLC_VERSION} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Release by default, but only when SLC is the top-level project: a host's build type is the host's.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# As a subproject (add_subdirectory of this repository) only the module is built unless asked for more.
option(SLC_BUILD_ENGINE   "Build the engine and the samples (needs EGL, OSMesa, OpenEXR, tinygltf)" ${PROJECT_IS_TOP_LEVEL})
option(SLC_BUILD_TESTS    "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(SLC_BUILD_VIEWER   "Build slc_viewer (needs GLFW and Dear ImGui)" ${PROJECT_IS_TOP_LEVEL})
option(SLC_BUILD_BENCH    "Build slc_bench (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(SLC_SANITIZE       "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLC_FUZZ           "Build the glTF loader's libFuzzer target tests/fuzz (needs clang)" OFF)

set(SLC_WARNINGS -Wall -Wextra)
if(SLC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SlcEmbedShaders)

find_package(glm REQUIRED)
if(SLC_BUILD_ENGINE)
  find_package(OpenGL REQUIRED)
  find_package(nlohmann_json REQUIRED)
endif()

if(SLC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(modules/slc)
if(SLC_BUILD_ENGINE)
  add_subdirectory(engine)
  add_subdirectory(samples)
endif()
if(SLC_BUILD_TESTS)
  # The module's tests live beside it; its GL tests borrow the engine's contexts (test code only).
  add_subdirectory(modules/slc/tests)
  if(SLC_BUILD_ENGINE)
    add_subdirectory(tests)
  endif()
endif()
if(SLC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
