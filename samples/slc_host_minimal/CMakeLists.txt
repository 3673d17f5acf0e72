# slc_host_minimal: a small deferred renderer that is not the engine, built against the *installed* SLC
# package (find_package(slc CONFIG)) and loading GL its own way (libepoxy under EGL). HostMinimalGLTest
# installs the module, builds this project outside the tree and runs it.
cmake_minimum_required(VERSION 3.25)
project(slc_host_minimal LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(slc 0.1 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
add_executable(slc_host_minimal main.cpp)
target_link_libraries(slc_host_minimal PRIVATE slc::slc PkgConfig::EPOXY PkgConfig::EGL)
# The installed GLSL a host's shaders include (slc_rsm_write.glsl), read at run time.
target_compile_definitions(slc_host_minimal PRIVATE SLC_GLSL_DIR="${SLC_GLSL_DIR}")
