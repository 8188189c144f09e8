find_package(PNG REQUIRED)

# Non-template code for the concrete mesh type: registry, I/O glue, colour maps, rendering, CLI.
file(GLOB HF_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HF_TOOL_SOURCES EXCLUDE REGEX "head_features_main\\.cpp$")
add_library(CGAL_Head_features_tools STATIC ${HF_TOOL_SOURCES})
target_include_directories(CGAL_Head_features_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CGAL_Head_features_tools PUBLIC CGAL_Head_features PNG::PNG)
target_compile_options(CGAL_Head_features_tools PRIVATE ${HF_WARNINGS})

add_executable(head_features head_features_main.cpp)
target_link_libraries(head_features PRIVATE CGAL_Head_features_tools)
target_compile_options(head_features PRIVATE ${HF_WARNINGS})
install(TARGETS head_features)
