# Offline planning, in three stages that link only what they use:
#   routes      compile-time graph code: distance tables (Boost.Graph), robot
#               routes with the footprint (OMPL), the person-model builder;
#   learning    SARSA(lambda) and the training data (walks, trajectories);
#   evaluation  the paired benchmarks and their statistics.
# preprocess links routes only; the CLI links all three.
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
# Debian's OMPL 1.5.2 config sets variables only (OMPL_INCLUDE_DIR,
# OMPL_LIBRARIES); wrap them in one target, exported with the others so an
# installed foresight::routes links without extra find_package calls.
find_package(ompl REQUIRED)
add_library(foresight_ompl INTERFACE)
add_library(foresight::ompl ALIAS foresight_ompl)
set_target_properties(foresight_ompl PROPERTIES EXPORT_NAME ompl)
target_include_directories(foresight_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
target_link_libraries(foresight_ompl INTERFACE ${OMPL_LIBRARIES})
install(TARGETS foresight_ompl EXPORT foresightPlanningTargets)

# foresight_planning_stage(<stage> <PUBLIC deps...> [PRIVATE <deps...>])
function(foresight_planning_stage stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/src/*.cpp)
  add_library(foresight_${stage} ${sources})
  add_library(foresight::${stage} ALIAS foresight_${stage})
  set_target_properties(foresight_${stage} PROPERTIES EXPORT_NAME ${stage} OUTPUT_NAME foresight_${stage})
  target_include_directories(foresight_${stage} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${stage}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(foresight_${stage} ${ARGN})
  foresight_set_warnings(foresight_${stage})
  foresight_library(foresight_${stage})
  foresight_install_library(foresight_${stage} foresightPlanningTargets)
  install(DIRECTORY ${stage}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

foresight_planning_stage(routes PUBLIC foresight_runtime PRIVATE Boost::boost foresight_ompl)
foresight_planning_stage(learning PUBLIC foresight_runtime PRIVATE Boost::boost)
foresight_planning_stage(evaluation PUBLIC foresight_learning foresight_runtime)

# All of planning, for programs that want every stage.
add_library(foresight_planning INTERFACE)
add_library(foresight::planning ALIAS foresight_planning)
set_target_properties(foresight_planning PROPERTIES EXPORT_NAME planning)
target_link_libraries(foresight_planning INTERFACE foresight_routes foresight_learning foresight_evaluation)
install(TARGETS foresight_planning EXPORT foresightPlanningTargets)
