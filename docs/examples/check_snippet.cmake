# Fails when the code block of DOC between "<!-- robot-loop:begin" and
# "<!-- robot-loop:end -->" is not the code of SOURCE between its two
# "// [robot-loop]" marks (read one indentation level of 4 spaces shallower):
# the page shows exactly the loop that ctest builds and runs.
# usage: cmake -DDOC=docs/api.md -DSOURCE=docs/examples/robot_loop.cpp -P check_snippet.cmake
file(READ "${DOC}" doc)
file(READ "${SOURCE}" source)

string(FIND "${doc}" "<!-- robot-loop:begin" begin)
string(FIND "${doc}" "<!-- robot-loop:end -->" end)
if(begin EQUAL -1 OR end EQUAL -1)
  message(FATAL_ERROR "${DOC}: no robot-loop:begin / robot-loop:end marks")
endif()
math(EXPR length "${end} - ${begin}")
string(SUBSTRING "${doc}" ${begin} ${length} block)
string(FIND "${block}" "```cpp\n" open)
string(FIND "${block}" "```\n" close REVERSE)
if(open EQUAL -1 OR close EQUAL -1)
  message(FATAL_ERROR "${DOC}: the robot-loop marks hold no ```cpp block")
endif()
math(EXPR open "${open} + 7")
math(EXPR length "${close} - ${open}")
string(SUBSTRING "${block}" ${open} ${length} shown)

set(mark "    // [robot-loop]\n")
string(FIND "${source}" "${mark}" first)
string(FIND "${source}" "${mark}" last REVERSE)
if(first EQUAL -1 OR first EQUAL last)
  message(FATAL_ERROR "${SOURCE}: needs two '// [robot-loop]' marks")
endif()
string(LENGTH "${mark}" mark_length)
math(EXPR first "${first} + ${mark_length}")
math(EXPR length "${last} - ${first}")
string(SUBSTRING "${source}" ${first} ${length} code)
# (string(REGEX REPLACE) would match "^" again after each match: plain replaces.)
set(code "\n${code}")
string(REPLACE "\n    " "\n" code "${code}")
string(SUBSTRING "${code}" 1 -1 code)

if(NOT shown STREQUAL code)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/robot_loop.shown" "${shown}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/robot_loop.compiled" "${code}")
  message(FATAL_ERROR "${DOC}'s robot loop differs from ${SOURCE}'s; "
                      "diff robot_loop.shown robot_loop.compiled in ${CMAKE_CURRENT_BINARY_DIR}")
endif()
message(STATUS "${DOC}: the robot loop is the one in ${SOURCE}")
