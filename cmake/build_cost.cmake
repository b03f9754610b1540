# What makes the build cheaper (README "Building"), applied to a target by eyeplant_build_cheaply():
# - Unity builds: a target's files compiled in batches of EYEPLANT_UNITY_BATCH as one translation unit each, so that the
#   headers they share (Eigen, nlohmann/json, CLI11's inline classes, emitted again in every file that uses them) are
#   parsed and compiled once a batch. A file's own anonymous namespace is then shared with its batch: two files may
#   not define the same name in theirs (the build says which when they do).
# - Precompiled headers: the standard library, Eigen and nlohmann/json, compiled once. The static libraries share one
#   (they are compiled with the same flags, -fPIC); a program compiles its own (-fPIE) with the headers its files all
#   include (CLI11, GoogleTest). -Winvalid-pch, which CMake adds, with -Werror makes a header a file cannot use an
#   error rather than a silently slower build.
# EYEPLANT_FAST_BUILD=OFF compiles every file on its own and without precompiled headers, so that each file's includes
# are checked to stand on their own.
option(EYEPLANT_FAST_BUILD "Unity builds and precompiled headers" ON)
set(EYEPLANT_UNITY_BATCH 6 CACHE STRING "Source files compiled together in a unity build")

set(EYEPLANT_PCH_HEADERS
  <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <filesystem> <fstream> <functional> <map>
  <memory> <mutex> <optional> <sstream> <stdexcept> <string> <thread> <vector>
  <Eigen/Core> <Eigen/Dense> <nlohmann/json.hpp>)

if(EYEPLANT_FAST_BUILD)
  add_library(eyeplant_pch STATIC ${PROJECT_SOURCE_DIR}/cmake/build_cost.cpp)
  target_link_libraries(eyeplant_pch PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json eyeplant_warnings)
  target_compile_features(eyeplant_pch PRIVATE cxx_std_20)
  target_precompile_headers(eyeplant_pch PRIVATE ${EYEPLANT_PCH_HEADERS})
endif()

# eyeplant_build_cheaply(TARGET [HEADERS...]): TARGET compiled in unity batches from the precompiled headers; a static
# library reuses the shared ones, a program compiles its own with HEADERS added.
function(eyeplant_build_cheaply target)
  if(NOT EYEPLANT_FAST_BUILD)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${EYEPLANT_UNITY_BATCH})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY" AND NOT ARGN)
    target_precompile_headers(${target} REUSE_FROM eyeplant_pch)
  else()
    target_precompile_headers(${target} PRIVATE ${EYEPLANT_PCH_HEADERS} ${ARGN})
  endif()
endfunction()
