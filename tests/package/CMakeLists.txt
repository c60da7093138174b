# The installed package (issue 13): install this build into a fresh prefix, then configure,
# build and run tests/package/consumer against it with find_package(vtp). Fails when a
# public header includes something not installed, or the exported target misses a
# dependency.
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consume.cmake)
set_tests_properties(package.find_package_consumer PROPERTIES LABELS unit TIMEOUT 600)
