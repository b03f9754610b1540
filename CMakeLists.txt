cmake_minimum_required(VERSION 3.25)
project(eyeplant VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(EYEPLANT_WERROR "Treat warnings as errors" ON)
option(EYEPLANT_BUILD_TESTS "Build tests and benchmarks" ON)

add_library(eyeplant_warnings INTERFACE)
target_compile_options(eyeplant_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${EYEPLANT_WERROR}>:-Werror>)

# Every dependency comes from a Debian package; a missing one stops here with its package name.
function(eyeplant_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "eyeplant needs ${pkg}: install the Debian package '${debian}' "
                        "(or run deploy/install-deps.sh, which installs every dependency).")
  endif()
endfunction()

eyeplant_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
eyeplant_require(NLopt libnlopt-dev)
eyeplant_require(SUNDIALS libsundials-dev 6)
eyeplant_require(CycloneDDS cyclonedds-dev)
eyeplant_require(nlohmann_json nlohmann-json3-dev 3.10)
eyeplant_require(CLI11 libcli11-dev)
eyeplant_require(spdlog libspdlog-dev)
# libmatio ships a pkg-config file only
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MATIO QUIET IMPORTED_TARGET matio)
endif()
if(NOT MATIO_FOUND)
  message(FATAL_ERROR "eyeplant needs libmatio: install the Debian packages 'libmatio-dev pkg-config' "
                      "(or run deploy/install-deps.sh, which installs every dependency).")
endif()

add_subdirectory(core)
add_subdirectory(idl)
add_subdirectory(server)
add_subdirectory(client)

if(EYEPLANT_BUILD_TESTS)
  enable_testing()
  eyeplant_require(GTest "libgtest-dev libgmock-dev")
  eyeplant_require(benchmark libbenchmark-dev)
  add_subdirectory(tests)
endif()
