# Map compilation (offline). CGAL stays inside few translation units here:
# free_space_cgal.cpp (polygons, simplification, skeleton) and visibility_cgal.cpp.
find_package(CGAL REQUIRED)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
# Map images are read as nav2_map_server reads them: GraphicsMagick++
# (Debian's libgraphicsmagick++1-dev; map_image.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRAPHICSMAGICK REQUIRED IMPORTED_TARGET GLOBAL GraphicsMagick++)  # GLOBAL: the tests and fuzz targets link it too
file(GLOB FORESIGHT_PREPROCESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(foresight_preprocess ${FORESIGHT_PREPROCESS_SOURCES})
add_library(foresight::preprocess ALIAS foresight_preprocess)
set_target_properties(foresight_preprocess PROPERTIES EXPORT_NAME preprocess OUTPUT_NAME foresight_preprocess)
target_include_directories(foresight_preprocess PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foresight_preprocess
  PUBLIC foresight_runtime
  PRIVATE foresight_routes CGAL::CGAL octomap yaml-cpp PkgConfig::GRAPHICSMAGICK)
target_compile_definitions(foresight_preprocess PRIVATE FORESIGHT_VERSION="${PROJECT_VERSION}")
foresight_set_warnings(foresight_preprocess)
if(FORESIGHT_SANITIZE)
  # CGAL's arrangement iterators static_cast an Arr_face to the Arrangement's
  # derived Face type, which UBSan's vptr check reports inside CGAL headers;
  # keep every other UBSan check on these two files.
  set_source_files_properties(src/free_space_cgal.cpp src/visibility_cgal.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
foresight_library(foresight_preprocess)
foresight_install_library(foresight_preprocess foresightPreprocessTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
