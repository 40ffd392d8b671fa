# The install as a user's project sees it (docs/api.md, "Installing"):
#   consumer.install      `cmake --install` into a scratch prefix; the man page of every
#                         command and the bash completion are there
#   consumer.runtime      a project with find_package(foresight COMPONENTS runtime), with
#                         CGAL, OctoMap, OMPL, yaml-cpp, Boost, libpng and GraphicsMagick
#                         hidden from find_package, builds and loads an artifact the
#                         installed CLI compiled; then the same main.cpp built with
#                         c++ $(pkg-config --cflags --libs foresight-runtime)
#   consumer.compile_map  foresight_compile_map() rebuilds the artifact when the scenario,
#                         the map YAML or the image changes, and not otherwise
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(common -DFORESIGHT_BUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${work} -DPREFIX=${work}/prefix
           -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
           "-DCONSUMER_CXX_FLAGS=$<$<BOOL:${FORESIGHT_SANITIZE}>:-fsanitize=address,undefined>")
add_test(NAME consumer.install COMMAND ${CMAKE_COMMAND} ${common} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install.cmake)
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP consumer_prefix TIMEOUT 300)
add_test(NAME consumer.runtime
         COMMAND ${CMAKE_COMMAND} ${common} -DCXX=${CMAKE_CXX_COMPILER} -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/project
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_runtime_consumer.cmake)
add_test(NAME consumer.compile_map
         COMMAND ${CMAKE_COMMAND} ${common} -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/compile_map
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compile_map_consumer.cmake)
set_tests_properties(consumer.runtime consumer.compile_map PROPERTIES FIXTURES_REQUIRED consumer_prefix TIMEOUT 600)
