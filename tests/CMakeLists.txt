# Engine and end-to-end tests. Names ending in GLTest need a GL context (EGL on llvmpipe here).
# The GL fixture is header-only (support/gl_test.h): each test binds it to its own glkit copy.
add_library(slc_test_support INTERFACE)
target_include_directories(slc_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(slc_test_support INTERFACE slc_engine GTest::gtest_main)

# CPU tests.
add_executable(slc_engine_tests CliTest.cpp HeatmapTest.cpp ImageIoTest.cpp OutputFilesTest.cpp)
target_link_libraries(slc_engine_tests PRIVATE slc_render_app GTest::gtest_main)
target_compile_options(slc_engine_tests PRIVATE ${SLC_WARNINGS})
gtest_discover_tests(slc_engine_tests DISCOVERY_TIMEOUT 60)

# The glTF loader (CPU). SLC_TEST_SCENES: the third-party scenes kept in the repository (tests/scenes/README.md).
set(SLC_TEST_SCENES "${CMAKE_CURRENT_SOURCE_DIR}/scenes")
add_executable(slc_gltf_tests GltfTest.cpp)
target_link_libraries(slc_gltf_tests PRIVATE slc_engine nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(slc_gltf_tests PRIVATE SLC_TEST_SCENES="${SLC_TEST_SCENES}")
target_compile_options(slc_gltf_tests PRIVATE ${SLC_WARNINGS})
gtest_discover_tests(slc_gltf_tests DISCOVERY_TIMEOUT 60)

# GL tests (EGL surfaceless on llvmpipe; OSMesa where a test says so).
add_executable(slc_engine_gltests ContextGLTest.cpp EngineGLTest.cpp SlcSceneGLTest.cpp CliGLTest.cpp TiledGLTest.cpp TemporalGLTest.cpp RasterGLTest.cpp SceneGLTest.cpp
               VisibilityGLTest.cpp)
target_link_libraries(slc_engine_gltests PRIVATE slc_test_support slc_testing nlohmann_json::nlohmann_json)
target_compile_definitions(slc_engine_gltests PRIVATE SLC_RENDER_PATH="$<TARGET_FILE:slc_render>"
                           SLC_TEST_SCENES="${SLC_TEST_SCENES}")
target_compile_options(slc_engine_gltests PRIVATE ${SLC_WARNINGS})
add_dependencies(slc_engine_gltests slc_render)
gtest_discover_tests(slc_engine_gltests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The GLFW window back end needs an X server: Xvfb through xvfb-run.
find_program(XVFB_RUN xvfb-run)
add_executable(slc_glfw_gltests GlfwContextGLTest.cpp)
target_link_libraries(slc_glfw_gltests PRIVATE slc_engine PkgConfig::GLFW GTest::gtest_main)
if(XVFB_RUN)
  add_test(NAME GlfwContextGLTest.WindowWithCore45Context
           COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" $<TARGET_FILE:slc_glfw_gltests>)
  if(TARGET slc_viewer)
    add_test(NAME ViewerGLTest.ScriptedSession
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:slc_viewer>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_screenshot.png -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_session.cmake)
    add_test(NAME ViewerGLTest.RecordsAndReplaysAPath
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DVIEWER=$<TARGET_FILE:slc_viewer>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_path -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer_path.cmake)
  endif()
else()
  message(WARNING "xvfb-run not found: GlfwContextGLTest and ViewerGLTest are not registered (install xvfb)")
endif()

# Every shader stage through glslangValidator (it does not know Mesa's limits; EveryProgramCompiles does).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
# Two dumps, one per glkit copy: the module's programs (through its inside) and the engine's.
add_executable(slc_module_shader_dump ShaderDump.cpp)
target_link_libraries(slc_module_shader_dump PRIVATE slc_internals)
target_compile_definitions(slc_module_shader_dump PRIVATE SLC_DUMP_MODULE)
add_executable(slc_engine_shader_dump ShaderDump.cpp)
target_link_libraries(slc_engine_shader_dump PRIVATE slc_engine)
add_test(NAME ShaderValidate
         COMMAND ${CMAKE_COMMAND} "-DDUMPS=$<TARGET_FILE:slc_module_shader_dump>|$<TARGET_FILE:slc_engine_shader_dump>"
                 -DGLSLANG=${GLSLANG_VALIDATOR}
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/shader_dump -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_shaders.cmake)

# slc_bench and slc_viewer parse their flags as strictly as slc_render (samples/slc_render/flags.h).
function(slc_expect_exit name expected contains)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXPECTED=${expected} -DCONTAINS=${contains}
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
if(TARGET slc_bench)
  target_compile_definitions(slc_engine_gltests PRIVATE SLC_BENCH_PATH="$<TARGET_FILE:slc_bench>")
  add_dependencies(slc_engine_gltests slc_bench)
  slc_expect_exit(BenchFlagsTest.ScenesAreBuiltIn 2 "unknown built-in scene" $<TARGET_FILE:slc_bench> --scaling --scenes nowhere)
  slc_expect_exit(BenchFlagsTest.CullsAreHierarchicalOrFlat 2 "hierarchical or flat" $<TARGET_FILE:slc_bench> --scaling --culls tree)
  slc_expect_exit(BenchFlagsTest.VplsMustBeAnInteger 2 "--vpls" $<TARGET_FILE:slc_bench> --vpls 1e9)
  slc_expect_exit(BenchFlagsTest.SizeMustBeWxH 2 "--size" $<TARGET_FILE:slc_bench> --size 12x12x)
  slc_expect_exit(BenchFlagsTest.PixelTestsIsOnOrOff 2 "--pixel-tests" $<TARGET_FILE:slc_bench> --pixel-tests maybe)
  slc_expect_exit(BenchFlagsTest.CullIsHierarchicalOrFlat 2 "hierarchical or flat" $<TARGET_FILE:slc_bench> --cull tree)
  slc_expect_exit(BenchFlagsTest.TileListsAreSubTilesOrHalfz 2 "sub-tiles or halfz" $<TARGET_FILE:slc_bench> --tile-lists quads)
  slc_expect_exit(BenchFlagsTest.UnknownMethodIsNamed 2 "bogus" $<TARGET_FILE:slc_bench> --methods tiled,bogus)
  slc_expect_exit(BenchFlagsTest.SweepNeedsResults 2 "--results" $<TARGET_FILE:slc_bench> --sweep)
  slc_expect_exit(BenchFlagsTest.SweepTagNamesFiles 2 "lower-case letters" $<TARGET_FILE:slc_bench> --sweep --tag ../x --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepTilesAreBounded 2 "--tiles" $<TARGET_FILE:slc_bench> --sweep --tiles 8,64 --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepFiltersAreOnOrOff 2 "--filters" $<TARGET_FILE:slc_bench> --sweep --filters on,maybe --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepSizesAreWxH 2 "--sizes" $<TARGET_FILE:slc_bench> --sweep --sizes 160x90,12 --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepRefusesAnInvalidConfiguration 2 "at least interleave" $<TARGET_FILE:slc_bench> --sweep --sites 16 --interleaves 4,8 --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepErrorsAreOnAOrOff 2 "on, a or off" $<TARGET_FILE:slc_bench> --sweep --errors all --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepErrorsUpToSitesIsPositive 2 "--errors-up-to-sites" $<TARGET_FILE:slc_bench> --sweep --errors-up-to-sites 0 --results x.jsonl)
  slc_expect_exit(BenchFlagsTest.SweepScenesMustExist 2 "unknown built-in scene" $<TARGET_FILE:slc_bench> --sweep --scenes nowhere --errors off --results ${CMAKE_CURRENT_BINARY_DIR}/bench-flags.jsonl)
  # The benchmark suite's quick sweep at its smallest, then the results file's schema, error falling with
  # δ, the bias check and a report without FLIP (scripts/bench.py check). Debian's Python: the report plots
  # with its python3-matplotlib (scripts/setup.sh installs it).
  find_program(SLC_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  add_test(NAME BenchSuiteGLTest.QuickSweepHasTheSchemaAndErrorFallsWithDelta
           COMMAND ${SLC_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/bench.py check --bench $<TARGET_FILE:slc_bench>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/bench-check)
  set_tests_properties(BenchSuiteGLTest.QuickSweepHasTheSchemaAndErrorFallsWithDelta PROPERTIES TIMEOUT 600)
endif()
# scripts/bench.sh answers --help before it installs or builds anything, and refuses what it does not know.
find_program(SLC_BASH bash REQUIRED)
slc_expect_exit(BenchScriptTest.HelpIsUsage 0 "usage: scripts/bench.sh" ${SLC_BASH} ${PROJECT_SOURCE_DIR}/scripts/bench.sh --help)
slc_expect_exit(BenchScriptTest.UnknownOptionIsNamed 2 "unknown option '--fast'" ${SLC_BASH} ${PROJECT_SOURCE_DIR}/scripts/bench.sh --fast)
# The Python tools answer a missing or broken input with one line naming it, not a traceback.
function(slc_expect_clean_error name contains)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXPECTED=1 -DCONTAINS=${contains} -DREFUSES=Traceback
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()
find_program(SLC_PYTHON3 python3 REQUIRED)
slc_expect_clean_error(BenchScriptTest.ReportNamesAMissingResultsFile "bench_report: error: .*nowhere/results.jsonl"
                       ${SLC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/bench_report.py /nowhere/results.jsonl ${CMAKE_CURRENT_BINARY_DIR}/report-missing)
slc_expect_clean_error(BenchScriptTest.ReportNamesAFileThatIsNotJsonLines "bench_report: error: .*README.md"
                       ${SLC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/bench_report.py ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_BINARY_DIR}/report-bad)
slc_expect_clean_error(BenchScriptTest.BenchNamesAMissingBenchmark "bench.py: error: .*nowhere/slc_bench"
                       ${SLC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/bench.py run --bench /nowhere/slc_bench --out ${CMAKE_CURRENT_BINARY_DIR}/bench-missing --quick)
if(TARGET slc_viewer)
  slc_expect_exit(ViewerFlagsTest.SizeMustBeWxH 2 "--size" $<TARGET_FILE:slc_viewer> --size 12x12x)
endif()

# SLC inside another project: add_subdirectory(<repository>) keeps the host's build type and builds only the
# module; modules/slc configures on its own (with GLM alone).
add_test(NAME CMakeConsumerTest.AddSubdirectoryAndStandaloneModule
         COMMAND ${CMAKE_COMMAND} -DREPOSITORY=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cmake_consumer
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_consumer/consumer.cmake)
set_tests_properties(CMakeConsumerTest.AddSubdirectoryAndStandaloneModule PROPERTIES TIMEOUT 900)

# A foreign host (samples/slc_host_minimal: libepoxy under EGL, its own G-buffer and RSM) against the
# installed package, which must export no loader symbol.
set(SLC_HOST_FLAGS "")
if(SLC_SANITIZE)
  set(SLC_HOST_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME HostMinimalGLTest.InstalledPackageInAForeignHost
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/host_minimal -DGENERATOR=${CMAKE_GENERATOR}
                 "-DHOST_FLAGS=${SLC_HOST_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/host_minimal.cmake)
set_tests_properties(HostMinimalGLTest.InstalledPackageInAForeignHost PROPERTIES TIMEOUT 900)

# The complete example runs, and docs/integrating.md quotes it verbatim (readme_example.cmake).
if(TARGET slc_example)
  add_test(NAME ExampleGLTest.ReadmeExampleRuns COMMAND slc_example)
endif()
add_test(NAME ReadmeTest.QuotesTheCompiledExample
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/integrating.md
                 -DEXAMPLE=${PROJECT_SOURCE_DIR}/samples/slc_example/example.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)
