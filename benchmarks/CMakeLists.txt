# Google Benchmark programs; results are written to docs/benchmarks.md by
# scripts/run-benchmarks.sh, never checked by tests.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE foresight_cli benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FORESIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORESIGHT_SHARED_MAPS_DIR="${FORESIGHT_REAL_MAPS_DIR}")
  foresight_set_warnings(${name})
endforeach()
