# CPU tests of the module: no GL context needed (ctest -E GLTest runs them alone).
add_executable(slc_module_tests BoundsTest.cpp EstimatorTest.cpp ApiTest.cpp)
target_link_libraries(slc_module_tests PRIVATE slc::slc GTest::gtest_main)
target_compile_options(slc_module_tests PRIVATE ${SLC_WARNINGS})
gtest_discover_tests(slc_module_tests DISCOVERY_TIMEOUT 60)

# GL tests of the module (hand-built G-buffers and RSMs, EGL on llvmpipe). They borrow the engine's
# context code, test code only: the module itself never links the engine.
if(SLC_BUILD_ENGINE)
  add_executable(slc_module_gltests SlcGLTest.cpp TiledListGLTest.cpp ConservativeGLTest.cpp TechniqueGLTest.cpp
                 HostStateGLTest.cpp)
  target_link_libraries(slc_module_gltests PRIVATE slc_test_support)
  # TechniqueGLTest adds a technique through the module's internal interface.
  target_include_directories(slc_module_gltests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  target_compile_options(slc_module_gltests PRIVATE ${SLC_WARNINGS})
  gtest_discover_tests(slc_module_gltests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
