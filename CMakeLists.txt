cmake_minimum_required(VERSION 3.18)
project(CGAL_Head_features VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL's targets set no build type; an empty one means no -O and every assertion on
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HF_BUILD_TESTS "Build the test suite" ON)
option(HF_BUILD_EXAMPLES "Build the example programs" ON)
option(HF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# A build of only the readers' test programs with AddressSanitizer and UndefinedBehaviorSanitizer
# (./setup.sh sanitize): they compile the few sources they need instead of the tools library,
# whose sanitized build takes most of 20 minutes on 2 cores.
option(HF_SANITIZE_READER_TESTS "Build only the readers' tests, with ASan and UBSan" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# ---- terrain tools: GeoTIFF/GeoJSON through GDAL, tree crowns with OpenCV's HoughCircles ----
# The terrain headers need CGAL, Eigen and Boost only; the part of the tools library that writes
# GIS files and detects crowns needs GDAL and OpenCV imgproc. It is built, with the `terrain`
# command and the terrain tests, when both are found; -DHF_WITH_TERRAIN=OFF leaves it out, and the
# head and curvature tools build and test without either library.
set(HF_TERRAIN_DEPENDENCIES_FOUND OFF)
if(NOT DEFINED HF_WITH_TERRAIN OR HF_WITH_TERRAIN)
  find_package(GDAL QUIET)
  # Debian packages OpenCV's imgproc without a CMake config (that comes with the much larger libopencv-dev).
  find_path(HF_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
  find_library(HF_OPENCV_CORE_LIBRARY opencv_core)
  find_library(HF_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
  if(GDAL_FOUND AND HF_OPENCV_INCLUDE_DIR AND HF_OPENCV_CORE_LIBRARY AND HF_OPENCV_IMGPROC_LIBRARY)
    set(HF_TERRAIN_DEPENDENCIES_FOUND ON)
  endif()
endif()
option(HF_WITH_TERRAIN "Build the terrain tools (needs GDAL and OpenCV imgproc)" ${HF_TERRAIN_DEPENDENCIES_FOUND})
if(HF_WITH_TERRAIN AND NOT HF_TERRAIN_DEPENDENCIES_FOUND)
  message(FATAL_ERROR "HF_WITH_TERRAIN is ON but GDAL or OpenCV imgproc was not found "
                      "(install libgdal-dev and libopencv-imgproc-dev, or configure with -DHF_WITH_TERRAIN=OFF)")
endif()
if(HF_WITH_TERRAIN)
  message(STATUS "Terrain tools: on (GDAL ${GDAL_VERSION}, OpenCV imgproc)")
else()
  message(STATUS "Terrain tools: off (HF_WITH_TERRAIN=OFF: switched off, or GDAL or OpenCV imgproc not found); "
                 "head_features is built without terrain support")
endif()

# ---- the module: header-only, an INTERFACE target ----
add_library(CGAL_Head_features INTERFACE)
add_library(CGAL_Head_features::CGAL_Head_features ALIAS CGAL_Head_features)
target_include_directories(CGAL_Head_features INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Head_features INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::boost nlohmann_json::nlohmann_json)
target_compile_features(CGAL_Head_features INTERFACE cxx_std_17)

set(HF_WARNINGS -Wall -Wextra -Wpedantic)

# ---- tools: CLI, registry, rendering (non-template code) ----
# before the examples: each example is also a test, and add_test() before enable_testing() is dropped
if(HF_BUILD_TESTS)
  enable_testing()
endif()
if(HF_SANITIZE_READER_TESTS)
  enable_testing()
  add_subdirectory(test/sanitize)
  return()
endif()
add_subdirectory(src)
if(HF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HF_BUILD_TESTS)
  add_subdirectory(test)
endif()

# ---- install and package config, so that find_package(CGAL_Head_features) works ----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL_Head_features DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Head_features EXPORT CGAL_Head_featuresTargets)
install(EXPORT CGAL_Head_featuresTargets NAMESPACE CGAL_Head_features::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Head_features)
# the build tree is a package too: -DCGAL_Head_features_DIR=<build> uses the headers in place
export(EXPORT CGAL_Head_featuresTargets NAMESPACE CGAL_Head_features::
       FILE ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Head_featuresTargets.cmake)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Head_featuresConfig.cmake CONTENT [[
include(CMakeFindDependencyMacro)
find_dependency(CGAL 5.5)
find_dependency(Eigen3 3.4 NO_MODULE)
include(CGAL_Eigen3_support)
find_dependency(Boost 1.74)
find_dependency(nlohmann_json 3.10)
include("${CMAKE_CURRENT_LIST_DIR}/CGAL_Head_featuresTargets.cmake")
]] @ONLY)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Head_featuresConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Head_featuresConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Head_featuresConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Head_features)
