# Offline planning: graph tables (Boost.Graph), robot routes with the
# footprint (OMPL), policy learning.
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
# Debian's OMPL 1.5.2 config sets variables only (OMPL_INCLUDE_DIR,
# OMPL_LIBRARIES); wrap them in one target, exported with the others so an
# installed foresight::planning links without extra find_package calls.
find_package(ompl REQUIRED)
add_library(foresight_ompl INTERFACE)
add_library(foresight::ompl ALIAS foresight_ompl)
set_target_properties(foresight_ompl PROPERTIES EXPORT_NAME ompl)
target_include_directories(foresight_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(foresight_ompl INTERFACE ${OMPL_LIBRARIES})
install(TARGETS foresight_ompl EXPORT foresightTargets)
file(GLOB FORESIGHT_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foresight_planning STATIC ${FORESIGHT_PLANNING_SOURCES})
add_library(foresight::planning ALIAS foresight_planning)
set_target_properties(foresight_planning PROPERTIES EXPORT_NAME planning OUTPUT_NAME foresight_planning)
target_include_directories(foresight_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foresight_planning PUBLIC foresight_runtime PRIVATE Boost::boost foresight_ompl)
foresight_set_warnings(foresight_planning)
install(TARGETS foresight_planning EXPORT foresightTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
