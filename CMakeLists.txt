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
option(KESTREL_FUZZ "Build the libFuzzer targets: loaders, conditions, checkpoints, compare (needs clang)" OFF)
option(KESTREL_TSAN "Build with ThreadSanitizer" OFF)
# The CPU level the compiler targets. "auto" (the default) takes x86-64-v3 (AVX2, FMA, BMI2) when the
# machine that builds has it, and the compiler's portable baseline otherwise; a binary for other
# machines wants -DKESTREL_MARCH= (baseline) or a level of its own (tools/bench/README.md). Two levels
# give results that differ at round-off (fused multiply-adds, the widths of Eigen's packets).
set(KESTREL_MARCH "auto" CACHE STRING "Target CPU for -march: auto, empty (the compiler's portable default) or a CPU level")
# ThreadSanitizer's runtime cannot share a process with AddressSanitizer's.
if(KESTREL_TSAN AND (KESTREL_SANITIZE OR KESTREL_FUZZ))
  message(FATAL_ERROR "KESTREL_TSAN cannot be combined with KESTREL_SANITIZE or KESTREL_FUZZ (both use AddressSanitizer)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Nothing reads errno after a math call: without it sqrt is one instruction, with no call on the side
# for a negative argument (the results are the same).
add_compile_options(-fno-math-errno)
include(tools/cmake/target_cpu.cmake)
kestrel_target_cpu("${KESTREL_MARCH}" kestrel_march)
if(kestrel_march)
  add_compile_options(-march=${kestrel_march})
endif()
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
if(KESTREL_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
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
  # One libFuzzer target per input grammar (tests/fuzz/fuzz_NAME.cpp); tools/test runs each.
  foreach(target loaders condition checkpoint compare)
    add_executable(kestrel_fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
    target_link_libraries(kestrel_fuzz_${target} PRIVATE kestrel_engine)
    target_link_options(kestrel_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(kestrel_fuzz_${target} PRIVATE KESTREL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()
if(KESTREL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
