# How foresight's libraries are built and installed as a package
# (find_package(foresight COMPONENTS ...), pkg-config foresight-runtime;
# docs/api.md, "Installing"). Included once from the root CMakeLists.txt.
include(CheckCXXCompilerFlag)

# Shared by default, as a robotics library is packaged; -DBUILD_SHARED_LIBS=OFF
# builds static libraries, and the installed package then asks for the
# private dependencies too (cmake/foresightConfig.cmake.in).
option(BUILD_SHARED_LIBS "Build foresight's libraries shared (SONAME-versioned); OFF: static" ON)

# An installed program finds the installed libraries beside it; a packager
# who wants no RPATH passes -DCMAKE_INSTALL_RPATH= (empty).
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

# Calls inside one shared library may be inlined as in a static one: nobody
# interposes foresight's own functions.
check_cxx_compiler_flag(-fno-semantic-interposition FORESIGHT_HAVE_NO_SEMANTIC_INTERPOSITION)

# foresight_library(<target>): the SONAME is libforesight_<x>.so.MAJOR.MINOR
# (the ABI may change with every minor version before 1.0, as
# foresightConfigVersion.cmake's SameMinorVersion says).
function(foresight_library target)
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
                                             SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  if(BUILD_SHARED_LIBS AND FORESIGHT_HAVE_NO_SEMANTIC_INTERPOSITION)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

# foresight_install_library(<target> <export set>)
function(foresight_install_library target export_set)
  install(TARGETS ${target} EXPORT ${export_set}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# The package files, written after every target is defined: one export per
# component, the config with its components, and the runtime's .pc file.
function(foresight_install_package)
  include(CMakePackageConfigHelpers)
  set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/foresight)
  foreach(set Runtime Planning Preprocess Tools)
    install(EXPORT foresight${set}Targets NAMESPACE foresight:: DESTINATION ${cmake_dir})
  endforeach()
  set(FORESIGHT_SHARED_LIBS ${BUILD_SHARED_LIBS})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/foresightConfig.cmake.in
    ${PROJECT_BINARY_DIR}/foresightConfig.cmake INSTALL_DESTINATION ${cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/foresightConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/foresightConfig.cmake ${PROJECT_BINARY_DIR}/foresightConfigVersion.cmake
                ${PROJECT_SOURCE_DIR}/cmake/foresightCompileMap.cmake
          DESTINATION ${cmake_dir})

  # pkg-config: the prefix is found from the .pc file's own place, so the
  # file stays right under `cmake --install --prefix ...` and DESTDIR.
  file(RELATIVE_PATH pc_to_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
  string(REGEX REPLACE "/$" "" FORESIGHT_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  file(RELATIVE_PATH FORESIGHT_PC_LIBDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_LIBDIR})
  file(RELATIVE_PATH FORESIGHT_PC_INCLUDEDIR ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_INCLUDEDIR})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/foresight-runtime.pc.in ${PROJECT_BINARY_DIR}/foresight-runtime.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/foresight-runtime.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endfunction()
