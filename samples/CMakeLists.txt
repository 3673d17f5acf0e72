

# The CLI's logic is a library so that the tests can drive parsing and rendering without a process.
add_library(slc_render_app STATIC slc_render/flags.cpp slc_render/options.cpp slc_render/path.cpp slc_render/app.cpp)
target_include_directories(slc_render_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/slc_render)
target_link_libraries(slc_render_app PUBLIC slc_engine nlohmann_json::nlohmann_json)
target_compile_options(slc_render_app PRIVATE ${SLC_WARNINGS})

add_executable(slc_render slc_render/main.cpp)
target_link_libraries(slc_render PRIVATE slc_render_app)

if(SLC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(slc_bench slc_bench/main.cpp slc_bench/scaling.cpp slc_bench/sweep.cpp slc_bench/temporal.cpp
                           slc_bench/visibility.cpp)
  target_compile_definitions(slc_bench PRIVATE SLC_BUILD_TYPE="$<CONFIG>")
  target_link_libraries(slc_bench PRIVATE slc_render_app benchmark::benchmark)  # flags.h: the strict parsers
  target_compile_options(slc_bench PRIVATE ${SLC_WARNINGS})
endif()

if(SLC_BUILD_VIEWER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  add_executable(slc_viewer slc_viewer/main.cpp)
  target_link_libraries(slc_viewer PRIVATE slc_render_app PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
  target_compile_options(slc_viewer PRIVATE ${SLC_WARNINGS})
endif()

# The complete example of docs/integrating.md (samples/slc_example/example.cpp): a host of its own, libepoxy under EGL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLC_EXAMPLE_GL IMPORTED_TARGET epoxy egl)
if(SLC_EXAMPLE_GL_FOUND)
  add_executable(slc_example slc_example/example.cpp)
  target_link_libraries(slc_example PRIVATE slc::slc PkgConfig::SLC_EXAMPLE_GL)
  target_compile_options(slc_example PRIVATE ${SLC_WARNINGS})
else()
  message(WARNING "libepoxy not found: slc_example (docs/integrating.md's example) is not built (install libepoxy-dev)")
endif()
