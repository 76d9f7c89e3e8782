# kestrel_target_cpu(<level> <out-var>): the -march value for KESTREL_MARCH. "auto" asks the machine that
# builds, by compiling and running a probe with the compiler in use, whether it has every feature of
# x86-64-v3 that the compiler can name; anything else is taken as given.
function(kestrel_target_cpu level out)
  if(NOT level STREQUAL "auto")
    set(${out} "${level}" PARENT_SCOPE)
    return()
  endif()
  set(${out} "" PARENT_SCOPE)
  if(CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    message(STATUS "Kestrel: target CPU auto -> the compiler's portable default (not an x86-64 build host)")
    return()
  endif()
  set(probe "${CMAKE_BINARY_DIR}/CMakeFiles/kestrel_cpu_probe.cpp")
  # Clang 14 names fewer features than GCC; a CPU with AVX2, FMA and BMI2 has the rest of v3 (F16C,
  # MOVBE, LZCNT) in every design that has shipped.
  file(WRITE "${probe}" [=[
int main()
{
    __builtin_cpu_init();
    const bool v3 = __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                    __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                    __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt")
#ifndef __clang__
                    && __builtin_cpu_supports("f16c") && __builtin_cpu_supports("movbe") &&
                    __builtin_cpu_supports("lzcnt")
#endif
        ;
    return v3 ? 0 : 1;
}
]=])
  try_run(runs compiles "${CMAKE_BINARY_DIR}/CMakeFiles/kestrel_cpu_probe" "${probe}"
          COMPILE_DEFINITIONS -march=x86-64-v3)
  if(compiles AND runs EQUAL 0)
    message(STATUS "Kestrel: target CPU auto -> x86-64-v3 (this machine has AVX2, FMA and BMI2)")
    set(${out} "x86-64-v3" PARENT_SCOPE)
  else()
    message(STATUS "Kestrel: target CPU auto -> the compiler's portable default (no x86-64-v3 here)")
  endif()
endfunction()
