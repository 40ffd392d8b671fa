# Examples are docs (STYLE.md 14): every program here is built with the
# project against the in-tree targets, so a snippet in docs/ cannot rot.
add_executable(search_session_example search_session_example.cpp)
target_link_libraries(search_session_example PRIVATE foresight_runtime)
foresight_set_warnings(search_session_example)

# Smoke tests: --help, and one search on data/find1 compiled by the CLI.
if(FORESIGHT_BUILD_TESTS AND TARGET foresight)
  enable_testing()
  add_test(NAME example.search_session.help COMMAND search_session_example --help)
  add_test(NAME example.search_session.compile_find1
           COMMAND foresight compile ${PROJECT_SOURCE_DIR}/data/find1/scenario.yaml
                   -o ${CMAKE_CURRENT_BINARY_DIR}/find1.fsm)
  set_tests_properties(example.search_session.compile_find1 PROPERTIES FIXTURES_SETUP example_find1)
  add_test(NAME example.search_session.find1
           COMMAND search_session_example ${CMAKE_CURRENT_BINARY_DIR}/find1.fsm --method full --seed 3)
  set_tests_properties(example.search_session.find1 PROPERTIES FIXTURES_REQUIRED example_find1
                       PASS_REGULAR_EXPRESSION "person found")
endif()

add_executable(follow_session_example follow_session_example.cpp)
target_link_libraries(follow_session_example PRIVATE foresight_runtime)
foresight_set_warnings(follow_session_example)

# Smoke test: trajectories, a short training and a followed walk on data/follow.
if(FORESIGHT_BUILD_TESTS AND TARGET foresight)
  add_test(NAME example.follow_session.help COMMAND follow_session_example --help)
  add_test(NAME example.follow_session.prepare
           COMMAND sh -c "'$<TARGET_FILE:foresight>' compile '${PROJECT_SOURCE_DIR}/data/follow/scenario.yaml' -o follow.fsm -q && '$<TARGET_FILE:foresight>' follow-train '${PROJECT_SOURCE_DIR}/data/follow/scenario.yaml' -o follow.fsq --episodes 200 --particles 50 -q"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example.follow_session.prepare PROPERTIES FIXTURES_SETUP example_follow)
  add_test(NAME example.follow_session.follow
           COMMAND follow_session_example ${CMAKE_CURRENT_BINARY_DIR}/follow.fsm ${CMAKE_CURRENT_BINARY_DIR}/follow.fsq
                   --start office --steps 40)
  set_tests_properties(example.follow_session.follow PROPERTIES FIXTURES_REQUIRED example_follow
                       PASS_REGULAR_EXPRESSION "followed for 40 steps")
endif()

add_executable(assist_session_example assist_session_example.cpp)
target_link_libraries(assist_session_example PRIVATE foresight_runtime)
foresight_set_warnings(assist_session_example)

# Smoke test: find, follow and find again for 5 simulated minutes on data/follow's
# compiled map and the Q-tables of the follow example's short training.
if(FORESIGHT_BUILD_TESTS AND TARGET foresight)
  add_test(NAME example.assist_session.help COMMAND assist_session_example --help)
  add_test(NAME example.assist_session.run
           COMMAND assist_session_example ${CMAKE_CURRENT_BINARY_DIR}/follow.fsm ${CMAKE_CURRENT_BINARY_DIR}/follow.fsq
                   --seed 2 --minutes 5)
  set_tests_properties(example.assist_session.run PROPERTIES FIXTURES_REQUIRED example_follow
                       PASS_REGULAR_EXPRESSION "with the person [0-9.]+ % of 200 steps")
endif()

# docs/api.md's robot loop as a program: built, run on data/find1, and its
# snippet compared with the page's.
add_executable(robot_loop robot_loop.cpp)
target_link_libraries(robot_loop PRIVATE foresight_runtime)
foresight_set_warnings(robot_loop)
if(FORESIGHT_BUILD_TESTS AND TARGET foresight)
  add_test(NAME example.robot_loop.help COMMAND robot_loop --help)
  add_test(NAME example.robot_loop.find1 COMMAND robot_loop ${CMAKE_CURRENT_BINARY_DIR}/find1.fsm)
  set_tests_properties(example.robot_loop.find1 PROPERTIES FIXTURES_REQUIRED example_find1
                       PASS_REGULAR_EXPRESSION "found the person after [0-9.]+ s")
  add_test(NAME example.robot_loop.snippet
           COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/api.md
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/robot_loop.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/check_snippet.cmake)
endif()
