find_package(PNG REQUIRED)

# Non-template code for the concrete mesh type: registry, I/O glue, colour maps, rendering, the
# head pipeline, the estimator studies. Everything here needs the header library and libpng only.
set(HF_CLI_SOURCES cli_commands.cpp cli_common.cpp cli_compare.cpp cli_curvature.cpp cli_head.cpp
                   cli_head_steps.cpp cli_render.cpp)
set(HF_TERRAIN_TOOL_SOURCES terrain_grid_io.cpp terrain_pipeline.cpp tree_crowns.cpp crown_study.cpp)
set(HF_TERRAIN_CLI_SOURCES cli_terrain.cpp)
file(GLOB HF_TOOL_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HF_TOOL_SOURCES head_features_main.cpp ${HF_CLI_SOURCES} ${HF_TERRAIN_TOOL_SOURCES}
                 ${HF_TERRAIN_CLI_SOURCES})
add_library(CGAL_Head_features_tools STATIC ${HF_TOOL_SOURCES})
target_include_directories(CGAL_Head_features_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CGAL_Head_features_tools PUBLIC CGAL_Head_features PNG::PNG)
target_compile_options(CGAL_Head_features_tools PRIVATE ${HF_WARNINGS})

# The terrain tools: GeoTIFF and GeoJSON output through GDAL, the terrain pipeline, tree crowns
# with OpenCV's HoughCircles and the crown detection study (see HF_WITH_TERRAIN).
if(HF_WITH_TERRAIN)
  add_library(HF_OpenCV_imgproc INTERFACE)
  target_include_directories(HF_OpenCV_imgproc SYSTEM INTERFACE ${HF_OPENCV_INCLUDE_DIR})
  target_link_libraries(HF_OpenCV_imgproc INTERFACE ${HF_OPENCV_IMGPROC_LIBRARY} ${HF_OPENCV_CORE_LIBRARY})
  add_library(CGAL_Head_features_terrain_tools STATIC ${HF_TERRAIN_TOOL_SOURCES})
  target_link_libraries(CGAL_Head_features_terrain_tools PUBLIC CGAL_Head_features_tools
                        PRIVATE GDAL::GDAL HF_OpenCV_imgproc)
  target_compile_options(CGAL_Head_features_terrain_tools PRIVATE ${HF_WARNINGS})
endif()

# The command-line tool; without the terrain tools its `terrain` command and `compare --crowns`
# say so and exit 1.
add_executable(head_features head_features_main.cpp ${HF_CLI_SOURCES})
target_link_libraries(head_features PRIVATE CGAL_Head_features_tools)
if(HF_WITH_TERRAIN)
  target_sources(head_features PRIVATE ${HF_TERRAIN_CLI_SOURCES})
  target_link_libraries(head_features PRIVATE CGAL_Head_features_terrain_tools)
  set(HF_WITH_TERRAIN_VALUE 1)
else()
  set(HF_WITH_TERRAIN_VALUE 0)
endif()
# only the two units that differ with and without terrain see the switch, only main the version
set_source_files_properties(cli_commands.cpp cli_compare.cpp PROPERTIES
  COMPILE_DEFINITIONS CGAL_HEAD_FEATURES_WITH_TERRAIN=${HF_WITH_TERRAIN_VALUE})
set_source_files_properties(head_features_main.cpp PROPERTIES
  COMPILE_DEFINITIONS CGAL_HEAD_FEATURES_VERSION="${PROJECT_VERSION}")
target_compile_options(head_features PRIVATE ${HF_WARNINGS})
install(TARGETS head_features)
