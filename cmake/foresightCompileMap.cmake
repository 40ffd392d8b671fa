# foresight_compile_map(TARGET <name> INPUT <scenario.yaml | map.yaml | map.bt | map.ot>
#                       OUTPUT <map.fsm> [EXCLUDE_FROM_ALL] [OPTIONS <compile options>...])
#
# Compiles a map as a build step: a custom target <name> (built by default)
# that runs `foresight compile INPUT -o OUTPUT [OPTIONS...]`. The compiler
# writes a depfile naming every file it read (the scenario, the map YAML it
# names, the image or OctoMap), so the artifact is rebuilt when any of them
# (or the foresight executable) changes, and not otherwise. Relative INPUT
# is taken from the current source folder, relative OUTPUT from the current
# binary folder. OPTIONS go to `foresight compile` (e.g. --threads 4
# --distance-tables on-demand); see `foresight compile --help`.
#
# Comes with find_package(foresight) (foresightConfig.cmake) and is included
# by foresight's own build, where foresight::foresight is the in-tree CLI.
function(foresight_compile_map)
  cmake_parse_arguments(PARSE_ARGV 0 FCM "EXCLUDE_FROM_ALL" "TARGET;INPUT;OUTPUT" "OPTIONS")
  foreach(required TARGET INPUT OUTPUT)
    if(NOT FCM_${required})
      message(FATAL_ERROR "foresight_compile_map: ${required} is required")
    endif()
  endforeach()
  if(FCM_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "foresight_compile_map: unexpected arguments: ${FCM_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET foresight::foresight)
    message(FATAL_ERROR "foresight_compile_map: the foresight::foresight executable is not known here")
  endif()
  get_filename_component(input "${FCM_INPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  get_filename_component(output "${FCM_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  if(NOT EXISTS "${input}")
    message(FATAL_ERROR "foresight_compile_map: INPUT ${input} does not exist")
  endif()
  get_filename_component(output_dir "${output}" DIRECTORY)
  file(MAKE_DIRECTORY "${output_dir}")
  set(all ALL)
  if(FCM_EXCLUDE_FROM_ALL)
    set(all)
  endif()
  add_custom_command(
    OUTPUT "${output}"
    COMMAND foresight::foresight compile "${input}" -o "${output}" --depfile "${output}.d" --quiet ${FCM_OPTIONS}
    DEPENDS "${input}" "$<TARGET_FILE:foresight::foresight>"
    DEPFILE "${output}.d"
    COMMENT "foresight: compiling ${FCM_OUTPUT}"
    VERBATIM)
  add_custom_target(${FCM_TARGET} ${all} DEPENDS "${output}")
endfunction()
