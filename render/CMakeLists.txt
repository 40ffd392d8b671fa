# foresight_render: everything that draws. The debug pictures (map, graph,
# visibility, a search or following moment, a route), the plots of the
# benches, and the interactive viewer page (`foresight view`), on one set of
# layers, colours and legends. `foresight render` and `foresight view` are
# thin front ends over it (tools/). Cairo stays behind this library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
find_package(nlohmann_json REQUIRED)
file(GLOB FORESIGHT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The page's markup, script and style are source files in web/, inlined into
# the library at build time (embed_web_assets.cmake), not strings in C++.
set(FORESIGHT_WEB_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.css
                         ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js)
set(FORESIGHT_WEB_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${FORESIGHT_WEB_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${FORESIGHT_WEB_ASSETS_CPP}" "-DINPUTS=${FORESIGHT_WEB_ASSETS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  DEPENDS ${FORESIGHT_WEB_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web_assets.cmake
  COMMENT "Inlining the viewer's markup, script and style"
  VERBATIM)

add_library(foresight_render STATIC ${FORESIGHT_RENDER_SOURCES} ${FORESIGHT_WEB_ASSETS_CPP})
target_include_directories(foresight_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(foresight_render PUBLIC foresight_planning foresight_runtime
                                       PRIVATE PkgConfig::CAIRO nlohmann_json::nlohmann_json)
foresight_set_warnings(foresight_render)
