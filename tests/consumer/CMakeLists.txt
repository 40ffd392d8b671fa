# Proves the install works: install foresight into a scratch prefix, then build
# a tiny outside project with find_package(foresight) and run it.
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND}
    -DFORESIGHT_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCONSUMER_CXX_FLAGS=$<$<BOOL:${FORESIGHT_SANITIZE}>:-fsanitize=address,undefined>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 900)
