# One program per feature, examples/<feature>_example.cpp; each is also a CTest smoke test
# (run without arguments, it generates or finds its own input).
file(GLOB HF_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_example.cpp)
foreach(source ${HF_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  set(tools CGAL_Head_features_tools)
  if(name MATCHES "^terrain_")  # the terrain pipeline: GDAL and OpenCV (HF_WITH_TERRAIN)
    if(NOT HF_WITH_TERRAIN)
      continue()
    endif()
    set(tools CGAL_Head_features_terrain_tools)
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${tools})
  target_compile_options(${name} PRIVATE ${HF_WARNINGS})
  target_compile_definitions(${name} PRIVATE HF_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/.samples")
  # An example that reads a head links the tools library's instances of the reader and the head
  # finders (src/mesh_template_instances.h) instead of compiling them again; its source shows only
  # the header library.
  file(STRINGS ${source} reads_mesh REGEX "read_triangle_mesh")
  if(reads_mesh)
    target_compile_options(${name} PRIVATE -include ${PROJECT_SOURCE_DIR}/src/mesh_template_instances.h)
  endif()
  if(HF_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example.${name} PROPERTIES TIMEOUT 600)
  endif()
endforeach()
