# The kestrel command line.
file(GLOB KESTREL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kestrel ${KESTREL_CLI_SOURCES})
target_include_directories(kestrel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(kestrel PRIVATE kestrel_engine)
set_target_properties(kestrel PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(kestrel PRIVATE KESTREL_DEFAULT_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/nasa/atmos_06.xml")
