# Fuzz targets, one per file reader (fuzz/README.md). Every target is built
# two ways:
#   - always: <name>_fuzz_replay, the target with replay_main.cpp, and the
#     ctest test fuzz_<name>_replay over its seed corpus and its fixed crash
#     fixtures (a few hundred small files: CI compiles the targets and replays
#     them in well under a second each);
#   - with clang and -DFORESIGHT_FUZZ=ON (scripts/fuzz.sh configures build-fuzz
#     so): <name>_fuzz, linked with libFuzzer, and the ctest smoke
#     fuzz_<name>_smoke (-runs=10000 over the seed corpus).
# Crash fixtures: tests/fixtures/fuzz/<name>/crash/ (fixed; replayed, must
# pass) and tests/fixtures/fuzz/<name>/open/ (found, not fixed yet: one test
# each, fuzz_<name>_open_<file>, DISABLED in a regular build and expected to
# fail (WILL_FAIL) in the sanitizer build; move the file to crash/ with the fix).
option(FORESIGHT_FUZZ "Build the fuzz targets with libFuzzer (clang; scripts/fuzz.sh)" OFF)

set(FORESIGHT_FUZZ_FIXTURES ${PROJECT_SOURCE_DIR}/tests/fixtures)
set(FORESIGHT_FUZZ_CORPUS ${FORESIGHT_FUZZ_FIXTURES}/fuzz)

if(FORESIGHT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FORESIGHT_FUZZ needs clang (CC=clang CXX=clang++); scripts/fuzz.sh configures it")
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(FATAL_ERROR "FORESIGHT_FUZZ: every library must be compiled with "
                        "-fsanitize=fuzzer-no-link,address,undefined (CMAKE_CXX_FLAGS); scripts/fuzz.sh does that")
  endif()
  # CGAL's arrangement iterators downcast a face base to a class it is not
  # (Arrangement_2_iterators.h, I_Filtered_iterator), which UBSan's vptr check
  # reports while the fixture map compiles (fixture_map.hpp); that is CGAL's
  # design, not a reader's bug. The readers in preprocess keep every other check.
  target_compile_options(foresight_preprocess PRIVATE -fno-sanitize=vptr)
endif()

# The replay main, compiled once for every target.
add_library(foresight_fuzz_replay_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
foresight_set_warnings(foresight_fuzz_replay_main)

# foresight_fuzz_target(<name> MAX_LEN <bytes> LIBS <targets...> [CORPUS <more seed folders...>])
function(foresight_fuzz_target name)
  cmake_parse_arguments(F "" "MAX_LEN" "LIBS;CORPUS" ${ARGN})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  set(own ${FORESIGHT_FUZZ_CORPUS}/${name})
  set(corpus ${own}/seed ${F_CORPUS})
  if(EXISTS ${own}/crash)
    list(APPEND corpus ${own}/crash)
  endif()

  add_executable(${name}_fuzz_replay ${source})
  target_link_libraries(${name}_fuzz_replay PRIVATE foresight_fuzz_replay_main)
  set(binaries ${name}_fuzz_replay)
  if(FORESIGHT_FUZZ)
    add_executable(${name}_fuzz ${source})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    list(APPEND binaries ${name}_fuzz)
  endif()
  foreach(binary ${binaries})
    target_include_directories(${binary} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${binary} PRIVATE ${F_LIBS})
    target_compile_definitions(${binary} PRIVATE FORESIGHT_FUZZ_FIXTURES_DIR="${FORESIGHT_FUZZ_FIXTURES}")
    foresight_set_warnings(${binary})
  endforeach()

  add_test(NAME fuzz_${name}_replay COMMAND ${name}_fuzz_replay ${corpus})
  set_tests_properties(fuzz_${name}_replay PROPERTIES TIMEOUT 300 LABELS fuzz)

  file(GLOB open CONFIGURE_DEPENDS ${own}/open/*)
  foreach(input ${open})
    get_filename_component(input_name ${input} NAME)
    add_test(NAME fuzz_${name}_open_${input_name} COMMAND ${name}_fuzz_replay ${input})
    if(FORESIGHT_FUZZ)
      set_tests_properties(fuzz_${name}_open_${input_name} PROPERTIES WILL_FAIL TRUE TIMEOUT 120 LABELS fuzz)
    else()
      set_tests_properties(fuzz_${name}_open_${input_name} PROPERTIES DISABLED TRUE LABELS fuzz)
    endif()
  endforeach()

  if(FORESIGHT_FUZZ)
    # libFuzzer writes new inputs into its first corpus folder: a scratch one
    # in the build tree, never the seeds in the source tree.
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/smoke/${name})
    file(MAKE_DIRECTORY ${scratch}/corpus ${scratch}/artifacts)
    set(dict)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
      set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
    endif()
    add_test(NAME fuzz_${name}_smoke
             COMMAND ${name}_fuzz -runs=10000 -seed=1 -max_len=${F_MAX_LEN} -rss_limit_mb=2048 -timeout=10
                     ${dict} -artifact_prefix=${scratch}/artifacts/ ${scratch}/corpus ${corpus})
    set_tests_properties(fuzz_${name}_smoke PROPERTIES TIMEOUT 600 LABELS fuzz)
  endif()
  # For scripts/fuzz.sh: one line per target, "<name> <max_len> <seed folders...>".
  string(REPLACE ";" " " corpus_list "${corpus}")
  file(APPEND ${PROJECT_BINARY_DIR}/fuzz_targets.txt.in "${name} ${F_MAX_LEN} ${corpus_list}\n")
endfunction()

file(WRITE ${PROJECT_BINARY_DIR}/fuzz_targets.txt.in "")

foresight_fuzz_target(ros_map MAX_LEN 8192 LIBS foresight_preprocess)
# The GraphicsMagick image reader alone, on raw image bytes (a private header of preprocess/src).
foresight_fuzz_target(map_image MAX_LEN 16384 LIBS foresight_preprocess)
target_include_directories(map_image_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/preprocess/src)
if(FORESIGHT_FUZZ)
  target_include_directories(map_image_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/preprocess/src)
endif()
foresight_fuzz_target(octomap MAX_LEN 16384 LIBS foresight_preprocess)
foresight_fuzz_target(scenario MAX_LEN 4096 LIBS foresight_preprocess
                      CORPUS ${FORESIGHT_FUZZ_FIXTURES}/scenarios ${FORESIGHT_FUZZ_FIXTURES}/cli)
foresight_fuzz_target(artifact MAX_LEN 32768 LIBS foresight_runtime)
foresight_fuzz_target(q_table MAX_LEN 8192 LIBS foresight_runtime)
foresight_fuzz_target(trajectories MAX_LEN 16384 LIBS foresight_cli)
foresight_fuzz_target(route_json MAX_LEN 4096 LIBS foresight_cli)
foresight_fuzz_target(follow_episode MAX_LEN 16384 LIBS foresight_cli)
foresight_fuzz_target(assist_episode MAX_LEN 16384 LIBS foresight_cli)
foresight_fuzz_target(walk_csv MAX_LEN 8192 LIBS foresight_learning)

# Rewritten only when it changes, so reconfiguring does not touch its time.
configure_file(${PROJECT_BINARY_DIR}/fuzz_targets.txt.in ${PROJECT_BINARY_DIR}/fuzz_targets.txt COPYONLY)
