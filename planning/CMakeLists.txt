# Offline planning: graph tables (Boost.Graph); later OMPL routes and policy learning.
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
file(GLOB FORESIGHT_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foresight_planning STATIC ${FORESIGHT_PLANNING_SOURCES})
add_library(foresight::planning ALIAS foresight_planning)
set_target_properties(foresight_planning PROPERTIES EXPORT_NAME planning OUTPUT_NAME foresight_planning)
target_include_directories(foresight_planning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foresight_planning PUBLIC foresight_runtime PRIVATE Boost::boost)
foresight_set_warnings(foresight_planning)
install(TARGETS foresight_planning EXPORT foresightTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
