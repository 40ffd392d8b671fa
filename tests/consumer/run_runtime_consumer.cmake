# consumer.runtime: a robot-side project against the installed runtime alone,
# with CMake and then with pkg-config.
include(${CMAKE_CURRENT_LIST_DIR}/consumer_common.cmake)
set(work ${WORK_DIR}/runtime)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})
run(${PREFIX}/bin/foresight compile ${SOURCE_DIR}/data/find1/scenario.yaml -o ${work}/find1.fsm --quiet)

# What the runtime must not need: find_package fails for each of these.
set(hidden)
foreach(package CGAL octomap ompl yaml-cpp Boost PNG GraphicsMagick PkgConfig)
  list(APPEND hidden -DCMAKE_DISABLE_FIND_PACKAGE_${package}=TRUE)
endforeach()
run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${work}/build -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" ${hidden})
run(${CMAKE_COMMAND} --build ${work}/build -j2)
run(${work}/build/consumer_runtime ${work}/find1.fsm)
message(STATUS "CMake consumer: ${run_output}")

# The shared libraries it loads: none of the map compiler's or the planner's.
find_program(LDD ldd)
if(LDD)
  run(${LDD} ${work}/build/consumer_runtime)
  if(run_output MATCHES "(CGAL|gmp|mpfr|octo|ompl|yaml|boost|png|GraphicsMagick|foresight_(preprocess|routes|learning))")
    message(FATAL_ERROR "the runtime consumer loads ${CMAKE_MATCH_1}:\n${run_output}")
  endif()
endif()

# pkg-config, as `c++ main.cpp $(pkg-config --cflags --libs foresight-runtime)`.
find_program(PKG_CONFIG pkg-config REQUIRED)
file(GLOB pc_dirs ${PREFIX}/lib*/pkgconfig ${PREFIX}/lib/*/pkgconfig)
string(REPLACE ";" ":" pc_path "${pc_dirs}")
run(${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pc_path} ${PKG_CONFIG} --cflags --libs foresight-runtime)
string(STRIP "${run_output}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
separate_arguments(extra UNIX_COMMAND "${CONSUMER_CXX_FLAGS}")
run(${CXX} -std=c++17 ${extra} ${CONSUMER}/main.cpp ${flags} -o ${work}/consumer_pkg_config)
list(GET pc_dirs 0 pc_dir)
get_filename_component(lib_dir ${pc_dir} DIRECTORY)
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${lib_dir} ${work}/consumer_pkg_config ${work}/find1.fsm)
message(STATUS "pkg-config consumer: ${run_output}")
