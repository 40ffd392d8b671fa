# `import foresight`: the pybind11 extension `_foresight` and the package in
# front of it, built into ${PROJECT_BINARY_DIR}/python/foresight (importable
# with PYTHONPATH=build/python) whenever pybind11, Python's headers and NumPy
# are found; cmake --install puts the package where the system's python3
# finds it. Built and tested against Debian's /usr/bin/python3 (the one that
# sees apt's NumPy and pytest), not a python3 that comes first on PATH.
set(FORESIGHT_PYTHON_FOUND OFF PARENT_SCOPE)
if(FORESIGHT_SANITIZE)
  # An ASan-instrumented extension cannot load into an uninstrumented python3.
  message(STATUS "foresight: the Python module is not built with FORESIGHT_SANITIZE")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's)")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "foresight: the Python module is not built (pybind11 or Python 3's headers not found; "
                 "scripts/install-deps.sh installs pybind11-dev and python3-dev)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "foresight: the Python module is not built (${Python3_EXECUTABLE} has no NumPy; "
                 "scripts/install-deps.sh installs python3-numpy)")
  return()
endif()
message(STATUS "foresight: building the Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")
set(FORESIGHT_PYTHON_FOUND ON PARENT_SCOPE)

find_package(nlohmann_json REQUIRED)
file(GLOB FORESIGHT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (it would re-optimise every static library at each link, minutes on 2 cores).
pybind11_add_module(_foresight NO_EXTRAS ${FORESIGHT_PYTHON_SOURCES})
target_link_libraries(_foresight PRIVATE foresight_cli nlohmann_json::nlohmann_json)
target_compile_definitions(_foresight PRIVATE FORESIGHT_VERSION="${PROJECT_VERSION}")
foresight_set_warnings(_foresight)
set(FORESIGHT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/foresight)
set_target_properties(_foresight PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FORESIGHT_PYTHON_PACKAGE_DIR})
set(FORESIGHT_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f IN LISTS FORESIGHT_PYTHON_FILES)
  configure_file(foresight/${f} ${FORESIGHT_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

# lib/python3.X/dist-packages is on Debian python3's path under /usr and /usr/local.
set(FORESIGHT_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the foresight package, relative to the prefix")
install(TARGETS _foresight LIBRARY DESTINATION ${FORESIGHT_PYTHON_INSTALL_DIR}/foresight)
list(TRANSFORM FORESIGHT_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/foresight/)
install(FILES ${FORESIGHT_PYTHON_FILES} DESTINATION ${FORESIGHT_PYTHON_INSTALL_DIR}/foresight)
