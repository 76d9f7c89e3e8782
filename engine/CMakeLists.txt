# The engine library: every .cpp below engine/ belongs to it.
file(GLOB_RECURSE KESTREL_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kestrel_engine STATIC ${KESTREL_ENGINE_SOURCES})
target_include_directories(kestrel_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kestrel_engine PUBLIC Eigen3::Eigen tinyxml2::tinyxml2)
# A dispersion's draws must be the same on every platform: no fused multiply-add in the generator.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/batch/random.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
