# CPU tests of the module: no GL context needed (ctest -E GLTest runs them alone).
add_executable(slc_module_tests BoundsTest.cpp EstimatorTest.cpp ApiTest.cpp PackedVplTest.cpp SpecularTest.cpp
               BvhTest.cpp)
target_link_libraries(slc_module_tests PRIVATE slc_internals GTest::gtest_main)
target_compile_options(slc_module_tests PRIVATE ${SLC_WARNINGS})
gtest_discover_tests(slc_module_tests DISCOVERY_TIMEOUT 60)

# GL tests of the module (hand-built G-buffers and RSMs, EGL on llvmpipe), with the module's inside (its
# glkit copy slc::gl and its loader). They borrow the engine's GL-free context code and the header-only
# fixture, test code only: the module itself never links the engine.
if(SLC_BUILD_ENGINE)
  add_executable(slc_module_gltests SlcGLTest.cpp TiledListGLTest.cpp ConservativeGLTest.cpp TechniqueGLTest.cpp
                 HostStateGLTest.cpp)
  target_link_libraries(slc_module_gltests PRIVATE slc_internals slc_testing slc_engine_context GTest::gtest_main)
  target_include_directories(slc_module_gltests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(slc_module_gltests PRIVATE ${SLC_WARNINGS})
  gtest_discover_tests(slc_module_gltests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
