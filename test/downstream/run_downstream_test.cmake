# Installs the module into a scratch prefix, then configures and builds a tiny project that
# uses find_package(CGAL_Head_features) and links CGAL_Head_features::CGAL_Head_features: one
# program per package (curvature.h and selection.h, head.h, terrain.h with io/); then configures
# the same project against the build tree.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Unspecified
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/downstream -B ${WORK_DIR}/build -G ${GENERATOR}
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the downstream project failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the downstream project failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/downstream_meyer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the downstream program failed: ${rc}")
endif()
set(sample ${SOURCE_DIR}/.samples/mannequin-devil.off)
if(EXISTS ${sample})
  execute_process(COMMAND ${WORK_DIR}/build/downstream_landmarks ${sample} RESULT_VARIABLE rc)
else()
  execute_process(COMMAND ${WORK_DIR}/build/downstream_landmarks RESULT_VARIABLE rc)
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the downstream landmark program failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/downstream_terrain ${WORK_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the downstream terrain program failed: ${rc}")
endif()
# the build tree exports the same targets: the project configures against it without installing
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/downstream -B ${WORK_DIR}/build_tree -G ${GENERATOR}
                        -DCGAL_Head_features_DIR=${BUILD_DIR} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the downstream project against the build tree failed: ${rc}")
endif()
