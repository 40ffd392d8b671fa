# Script mode, at build time (tools/CMakeLists.txt): one man page per command
# with help2man, from the CLI's own --help and --version, so the pages list
# what the binary does. Commands and their one-line summaries come from
# `foresight --help` (the dispatch table in main_dispatch.cpp).
#   -DFORESIGHT=<binary> -DHELP2MAN=<help2man> -DOUT=<folder> -DSTAMP=<file>
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/bin")
execute_process(COMMAND "${FORESIGHT}" --help OUTPUT_VARIABLE usage RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FORESIGHT} --help failed (${rc})")
endif()

# The version once, from the binary; help2man then names each page after its
# program (foresight-compile), not after the first word of its --version line.
execute_process(COMMAND "${FORESIGHT}" --version OUTPUT_VARIABLE version_line RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT version_line MATCHES "([0-9]+\\.[0-9]+\\.[0-9]+)")
  message(FATAL_ERROR "${FORESIGHT} --version said: ${version_line}")
endif()
set(version "${CMAKE_MATCH_1}")

function(page program name_line)
  execute_process(COMMAND "${HELP2MAN}" --no-info --section=1 "--name=${name_line}" "--version-string=${version}"
                          "--output=${OUT}/${program}.1" "${OUT}/bin/${program}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man ${program} failed (${rc}): ${err}")
  endif()
endfunction()

# help2man runs a program; each command gets a two-line wrapper named after its page.
file(WRITE "${OUT}/bin/foresight" "#!/bin/sh\nexec '${FORESIGHT}' \"$@\"\n")
file(CHMOD "${OUT}/bin/foresight" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE)
page(foresight "foresighted people finding and following for a mobile robot")

string(REPLACE "\n" ";" lines "${usage}")
set(command "")
foreach(line IN LISTS lines)
  if(line MATCHES "^  ([a-z][a-z-]*)  ")
    set(command "${CMAKE_MATCH_1}")
  elseif(command AND line MATCHES "^      +([^ ].*)$")
    set(program "foresight-${command}")
    file(WRITE "${OUT}/bin/${program}" "#!/bin/sh\nexec '${FORESIGHT}' ${command} \"$@\"\n")
    file(CHMOD "${OUT}/bin/${program}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE)
    page(${program} "${CMAKE_MATCH_1}")
    set(command "")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}/bin")
file(WRITE "${STAMP}" "")
