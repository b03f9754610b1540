# EYEPLANT_ISA: the x86-64 level the build compiles for (README "The instruction set").
#   auto       x86-64-v3 (AVX2, FMA) when the machine that builds runs it, else the baseline
#   x86-64     the baseline every x86-64 runs: for a package that other machines install
#   x86-64-v2, x86-64-v3, x86-64-v4
# The objects are marked with the level they need (-mneeded), so that the loader of a machine below it refuses
# a program with "CPU ISA level is lower than required" instead of crashing on an illegal instruction.
# Sets EYEPLANT_ISA_LEVEL (the level compiled for, stated by --version and the provenance) and
# EYEPLANT_ISA_FLAGS (for every object: Eigen lays out and aligns its fixed-size types by the instruction set,
# so that objects compiled for two levels and linked together break).
set(EYEPLANT_ISA auto CACHE STRING "x86-64 level to compile for: auto, x86-64, x86-64-v2, x86-64-v3 or x86-64-v4")
set_property(CACHE EYEPLANT_ISA PROPERTY STRINGS auto x86-64 x86-64-v2 x86-64-v3 x86-64-v4)
set(levels x86-64 x86-64-v2 x86-64-v3 x86-64-v4)

if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  if(NOT EYEPLANT_ISA STREQUAL "auto")
    message(FATAL_ERROR "EYEPLANT_ISA=${EYEPLANT_ISA} names an x86-64 level, and this build is for "
                        "${CMAKE_SYSTEM_PROCESSOR}: leave it at auto (the compiler's default).")
  endif()
  set(EYEPLANT_ISA_LEVEL ${CMAKE_SYSTEM_PROCESSOR})
  set(EYEPLANT_ISA_FLAGS)
  return()
endif()

if(EYEPLANT_ISA STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  set(CMAKE_REQUIRED_QUIET ON)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }" EYEPLANT_BUILD_HOST_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(EYEPLANT_BUILD_HOST_RUNS_X86_64_V3)
    set(EYEPLANT_ISA_LEVEL x86-64-v3)
  else()
    set(EYEPLANT_ISA_LEVEL x86-64)
  endif()
elseif(EYEPLANT_ISA IN_LIST levels)
  set(EYEPLANT_ISA_LEVEL ${EYEPLANT_ISA})
else()
  message(FATAL_ERROR "EYEPLANT_ISA is '${EYEPLANT_ISA}': use auto, x86-64, x86-64-v2, x86-64-v3 or x86-64-v4.")
endif()
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mneeded EYEPLANT_COMPILER_MARKS_ISA_NEEDED)
set(EYEPLANT_ISA_FLAGS -march=${EYEPLANT_ISA_LEVEL})
if(EYEPLANT_COMPILER_MARKS_ISA_NEEDED)
  list(APPEND EYEPLANT_ISA_FLAGS -mneeded)
endif()
message(STATUS "eyeplant compiles for ${EYEPLANT_ISA_LEVEL} (EYEPLANT_ISA=${EYEPLANT_ISA})")
if(EYEPLANT_ISA STREQUAL "auto" AND NOT EYEPLANT_ISA_LEVEL STREQUAL "x86-64")
  # said once, where the level is chosen: what this tree builds, its install and its cpack .deb need this host's level
  message(STATUS "eyeplant: EYEPLANT_ISA=auto chose ${EYEPLANT_ISA_LEVEL}, this host's level: the programs, an install and a cpack .deb "
                 "of this build run only on machines that have it; configure with -DEYEPLANT_ISA=x86-64 for a package for any x86-64")
endif()
