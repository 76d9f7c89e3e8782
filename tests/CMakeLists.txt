find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB KESTREL_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(kestrel_tests ${KESTREL_UNIT_SOURCES})
target_link_libraries(kestrel_tests PRIVATE kestrel_engine Catch2::Catch2)
target_compile_definitions(kestrel_tests PRIVATE
  KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  KESTREL_DEFAULT_REFERENCE_DIR="${KESTREL_DEFAULT_REFERENCE_DIR}"
  KESTREL_CLI="$<TARGET_FILE:kestrel>")
add_dependencies(kestrel_tests kestrel)
catch_discover_tests(kestrel_tests PROPERTIES SKIP_REGULAR_EXPRESSION "KESTREL-SKIP")
