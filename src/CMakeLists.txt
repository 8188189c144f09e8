find_package(PNG REQUIRED)
# Terrain grids are written as GeoTIFF through GDAL; tree crowns are found with OpenCV's HoughCircles.
find_package(GDAL REQUIRED)
# Debian packages OpenCV's imgproc without a CMake config (that comes with the much larger libopencv-dev).
find_path(HF_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(HF_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(HF_OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
add_library(HF_OpenCV_imgproc INTERFACE)
target_include_directories(HF_OpenCV_imgproc SYSTEM INTERFACE ${HF_OPENCV_INCLUDE_DIR})
target_link_libraries(HF_OpenCV_imgproc INTERFACE ${HF_OPENCV_IMGPROC_LIBRARY} ${HF_OPENCV_CORE_LIBRARY})

# Non-template code for the concrete mesh type: registry, I/O glue, colour maps, rendering, CLI.
file(GLOB HF_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HF_TOOL_SOURCES EXCLUDE REGEX "head_features_main\\.cpp$")
add_library(CGAL_Head_features_tools STATIC ${HF_TOOL_SOURCES})
target_include_directories(CGAL_Head_features_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CGAL_Head_features_tools PUBLIC CGAL_Head_features PNG::PNG PRIVATE GDAL::GDAL HF_OpenCV_imgproc)
target_compile_options(CGAL_Head_features_tools PRIVATE ${HF_WARNINGS})

add_executable(head_features head_features_main.cpp)
target_link_libraries(head_features PRIVATE CGAL_Head_features_tools)
target_compile_options(head_features PRIVATE ${HF_WARNINGS})
install(TARGETS head_features)
