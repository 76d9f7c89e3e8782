cmake_minimum_required(VERSION 3.20)
project(Kestrel VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KESTREL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KESTREL_BUILD_TESTS "Build the test suite" ON)
option(KESTREL_FUZZ "Build the libFuzzer target of the loaders (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++ for "literal" + std::string at -O3
# (GCC bug 105329, fixed in GCC 13); it points at no fault of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(KESTREL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(KESTREL_BUILD_TESTS OFF)
endif()
if(KESTREL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)

# Where the public reference data lives when KESTREL_REFERENCE_DIR is not set at run time.
set(KESTREL_DEFAULT_REFERENCE_DIR "${CMAKE_SOURCE_DIR}/../shared/reference")

add_subdirectory(engine)
if(NOT KESTREL_FUZZ)
  add_subdirectory(tools)
endif()
if(KESTREL_FUZZ)
  add_executable(kestrel_fuzz_loaders tests/fuzz/fuzz_loaders.cpp)
  target_link_libraries(kestrel_fuzz_loaders PRIVATE kestrel_engine)
  target_link_options(kestrel_fuzz_loaders PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(kestrel_fuzz_loaders PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
if(KESTREL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
