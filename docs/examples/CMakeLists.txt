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
