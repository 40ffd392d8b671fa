# The `foresight` CLI: one binary, one file per subcommand, each a thin layer
# over the libraries (drawing: foresight_render, render/).
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
file(GLOB FORESIGHT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FORESIGHT_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# The subcommands as a library so tests can call them in-process too.
add_library(foresight_cli STATIC ${FORESIGHT_TOOL_SOURCES})
target_include_directories(foresight_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foresight_cli PUBLIC foresight_render foresight_preprocess foresight_planning foresight_runtime
  PRIVATE nlohmann_json::nlohmann_json Boost::program_options yaml-cpp)
target_compile_definitions(foresight_cli PRIVATE FORESIGHT_VERSION="${PROJECT_VERSION}")
foresight_set_warnings(foresight_cli)
add_executable(foresight main.cpp)
add_executable(foresight::foresight ALIAS foresight)  # foresight_compile_map() in-tree, as installed
target_link_libraries(foresight PRIVATE foresight_cli)
foresight_set_warnings(foresight)
install(TARGETS foresight EXPORT foresightToolsTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The diagnostics behind docs/finding-analysis.md (scripts/finding-diagnostics.sh
# runs it), built with everything else so that CI compiles it; it reads the
# runtime's private executor header (runtime/src).
add_executable(finding_diagnostics ${PROJECT_SOURCE_DIR}/scripts/finding_diagnostics.cpp)
target_include_directories(finding_diagnostics PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(finding_diagnostics PRIVATE foresight_runtime)
foresight_set_warnings(finding_diagnostics)

# Man pages, one per command, written at build time by help2man from the
# binary's --help and --version (tools/man/make_man_pages.cmake); bash
# completion (tools/completion/foresight.bash). Both installed with the CLI.
find_program(FORESIGHT_HELP2MAN help2man)
if(FORESIGHT_HELP2MAN)
  set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
  add_custom_command(
    OUTPUT ${man_dir}.stamp
    COMMAND ${CMAKE_COMMAND} -DFORESIGHT=$<TARGET_FILE:foresight> -DHELP2MAN=${FORESIGHT_HELP2MAN} -DOUT=${man_dir}
            -DSTAMP=${man_dir}.stamp -P ${CMAKE_CURRENT_SOURCE_DIR}/man/make_man_pages.cmake
    DEPENDS foresight ${CMAKE_CURRENT_SOURCE_DIR}/man/make_man_pages.cmake
    COMMENT "help2man: man pages of every foresight command"
    VERBATIM)
  add_custom_target(foresight_man_pages ALL DEPENDS ${man_dir}.stamp)
  install(DIRECTORY ${man_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
else()
  message(WARNING "help2man not found (Debian: help2man): no man pages are built or installed")
endif()
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/completion/foresight.bash
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/bash-completion/completions RENAME foresight)
