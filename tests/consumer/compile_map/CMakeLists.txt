cmake_minimum_required(VERSION 3.20)
project(foresight_compile_map_consumer LANGUAGES CXX)
find_package(foresight 0.1 REQUIRED COMPONENTS runtime)
# A map compiled as a build step (SCENARIO: a scratch copy of data/find1).
foresight_compile_map(TARGET find1_map INPUT ${SCENARIO} OUTPUT map.fsm)
