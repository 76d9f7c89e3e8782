# The kestrel command line.
file(GLOB KESTREL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kestrel ${KESTREL_CLI_SOURCES})
target_include_directories(kestrel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(kestrel PRIVATE kestrel_engine)
set_target_properties(kestrel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(kestrel PRIVATE KESTREL_DEFAULT_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/c172/takeoff.xml")

# Benchmarks and the instruction-count probe (tools/bench).
add_executable(kestrel_step_probe ${CMAKE_CURRENT_SOURCE_DIR}/bench/step_probe.cpp)
target_link_libraries(kestrel_step_probe PRIVATE kestrel_engine)
target_compile_definitions(kestrel_step_probe PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(kestrel_step_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
add_executable(kestrel_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench.cpp)
target_link_libraries(kestrel_bench PRIVATE kestrel_engine benchmark::benchmark Threads::Threads)
target_compile_definitions(kestrel_bench PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(kestrel_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
