find_package(GTest REQUIRED)
include(GoogleTest)

get_filename_component(HF_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
get_filename_component(HF_SHARED_TOOLS_DIR ${PROJECT_SOURCE_DIR}/../shared/tools ABSOLUTE)
set(HF_COMMON_DEFINITIONS
  HF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HF_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/.samples"
  HF_SHARED_DATA_DIR="${HF_SHARED_DATA_DIR}"
  HF_SHARED_TOOLS_DIR="${HF_SHARED_TOOLS_DIR}"
  HF_CLI_PATH="$<TARGET_FILE:head_features>")

# The tests compile at -O1 unless told otherwise: a third less compile time than -O3 on the heavy
# units (test_fitting_curvatures 103 -> 67 s), and the same results: nothing is built with
# -ffast-math, so no level reassociates a floating-point operation, and the x86-64 baseline has no
# fused multiply-add to contract into. The CLI, the tools library (with the instances the tests
# link) and the benchmarks keep the build type's flags.
set(HF_TEST_OPTIMIZATION "-O1" CACHE STRING "optimisation flag for the unit tests (empty: the build type's)")

# One executable per test_*.cpp; each links the tools library and gtest_main. The terrain tests
# (test_terrain_*.cpp) link the terrain tools too, and are left out of a build without them.
file(GLOB HF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${HF_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  set(tools CGAL_Head_features_tools)
  if(name MATCHES "^test_terrain_")
    if(NOT HF_WITH_TERRAIN)
      continue()
    endif()
    set(tools CGAL_Head_features_terrain_tools)
  endif()
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${tools} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${HF_COMMON_DEFINITIONS})
  if(name STREQUAL "test_cli")  # what the tool was built with
    target_compile_definitions(${name} PRIVATE HF_PROJECT_VERSION="${PROJECT_VERSION}"
                               HF_WITH_TERRAIN=$<BOOL:${HF_WITH_TERRAIN}>)
  endif()
  target_compile_options(${name} PRIVATE ${HF_WARNINGS} ${HF_TEST_OPTIMIZATION})
  add_dependencies(${name} head_features)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The package layers of the installed headers (test/layers/check_layers.cmake): no include runs up.
add_test(NAME IncludeLayers
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)

# Each installed header compiled on its own (-fsyntax-only, one generated unit per header). CGAL's
# headers make that about 8 min for all of them at -j1 on 2 cores, so the test is opt-in: configure
# with -DHF_TEST_HEADERS=ON, or build the target alone (cmake --build build --target hf_header_check).
option(HF_TEST_HEADERS "Add the test that compiles every public header on its own (slow)" OFF)
file(GLOB_RECURSE HF_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/CGAL_Head_features/*.h)
set(HF_HEADER_UNITS)
foreach(header ${HF_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER "${header}" unit)
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${unit}.cpp)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include <${header}>\n")
  list(APPEND HF_HEADER_UNITS ${unit})
endforeach()
add_library(hf_header_check OBJECT EXCLUDE_FROM_ALL ${HF_HEADER_UNITS})
target_link_libraries(hf_header_check PRIVATE CGAL_Head_features)
target_compile_options(hf_header_check PRIVATE -fsyntax-only ${HF_WARNINGS})
if(HF_TEST_HEADERS)
  add_test(NAME HeadersCompileAlone
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target hf_header_check)
  set_tests_properties(HeadersCompileAlone PROPERTIES TIMEOUT 3600 RUN_SERIAL TRUE)
endif()

# A downstream project configured against the installed package and built.
add_test(NAME DownstreamFindPackage
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream_test.cmake)
set_tests_properties(DownstreamFindPackage PROPERTIES TIMEOUT 600)

if(HF_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB HF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
    foreach(source ${HF_BENCH_SOURCES})
      get_filename_component(name ${source} NAME_WE)
      set(tools CGAL_Head_features_tools)
      if(name MATCHES "^benchmark_terrain")
        if(NOT HF_WITH_TERRAIN)
          continue()
        endif()
        set(tools CGAL_Head_features_terrain_tools)
      endif()
      add_executable(${name} ${source})
      target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${name} PRIVATE ${tools} benchmark::benchmark)
    endforeach()
  endif()
endif()
