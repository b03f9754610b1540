cmake_minimum_required(VERSION 3.25)
project(eyeplant VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# the static libraries go into the Python module too (a shared object)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(EYEPLANT_WERROR "Treat warnings as errors" ON)
option(EYEPLANT_BUILD_TESTS "Build tests and benchmarks" ON)

add_library(eyeplant_warnings INTERFACE)
target_compile_options(eyeplant_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${EYEPLANT_WERROR}>:-Werror>)
include(cmake/isa.cmake)
add_compile_options(${EYEPLANT_ISA_FLAGS})

# Every dependency comes from a Debian package; a missing one stops here with its package name.
function(eyeplant_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "eyeplant needs ${pkg}: install the Debian package '${debian}' "
                        "(or run deploy/install-deps.sh, which installs every build and run dependency).")
  endif()
endfunction()

eyeplant_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
eyeplant_require(NLopt libnlopt-dev)
eyeplant_require(SUNDIALS libsundials-dev 6)
eyeplant_require(CycloneDDS cyclonedds-dev)
eyeplant_require(nlohmann_json nlohmann-json3-dev 3.10)
eyeplant_require(CLI11 libcli11-dev)
eyeplant_require(spdlog libspdlog-dev)
eyeplant_require(GSL libgsl-dev)
eyeplant_require(Boost libboost-dev 1.74 CONFIG)  # header-only Beast and Asio (eyeplant view)
eyeplant_require(Threads libc6-dev)
include(cmake/build_cost.cmake)
# libmatio ships a pkg-config file only
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MATIO QUIET IMPORTED_TARGET matio)
endif()
if(PkgConfig_FOUND)
  pkg_check_modules(LIBSYSTEMD QUIET IMPORTED_TARGET libsystemd)
endif()
if(NOT LIBSYSTEMD_FOUND)
  message(FATAL_ERROR "eyeplant needs libsystemd (sd_notify): install the Debian package 'libsystemd-dev' "
                      "(or run deploy/install-deps.sh, which installs every build and run dependency).")
endif()
if(NOT MATIO_FOUND)
  message(FATAL_ERROR "eyeplant needs libmatio: install the Debian packages 'libmatio-dev pkg-config' "
                      "(or run deploy/install-deps.sh, which installs every build and run dependency).")
endif()

# The shipped data, laid out in the build tree as it is installed (<prefix>/share/eyeplant beside <prefix>/bin),
# so that both find it from their executable (core/common/data_dir.hpp).
foreach(f loopback.xml multihost.xml)
  configure_file(deploy/dds/${f} ${CMAKE_BINARY_DIR}/share/eyeplant/dds/${f} COPYONLY)
endforeach()

# eyeplant_folder_uses(TARGET FOLDER USES...): the folders above core/ link their target to what they may include (core
# layers by name, and the libraries wire, remote, bridge and view) and declare it, for Layers.IncludesFollowTheLayers.
function(eyeplant_folder_uses target folder)
  set(libs)
  foreach(u IN LISTS ARGN)
    list(APPEND libs eyeplant_${u})
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    target_link_libraries(${target} PUBLIC ${libs})
  else()
    target_link_libraries(${target} PRIVATE ${libs})
  endif()
  string(JOIN "," uses ${ARGN})
  set_property(GLOBAL APPEND PROPERTY EYEPLANT_FOLDERS "${folder}:${target}:${uses}")
endfunction()

# The installed headers' namespace folder, laid out in the build tree too: build/include/eyeplant/<layer> links to
# core/<layer> (and wire to idl/wire, remote to client/remote, eyeplant.h to idlc's output), so that every file
# includes "eyeplant/plant/plant_model.hpp" as a project built against the installed package does, and a user's own
# common/ or io/ cannot clash (eyeplant_include_link).
set(EYEPLANT_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${EYEPLANT_INCLUDE_ROOT}/eyeplant)
function(eyeplant_include_link from name)
  file(CREATE_LINK ${from} ${EYEPLANT_INCLUDE_ROOT}/eyeplant/${name} SYMBOLIC)
endfunction()

include(GNUInstallDirs)
add_subdirectory(core)
add_subdirectory(idl)
add_subdirectory(server)
add_subdirectory(client)

option(EYEPLANT_BUILD_PYTHON "Build the Python module (pybind11)" ON)
if(EYEPLANT_BUILD_PYTHON)
  # Debian's interpreter, whose numpy and pytest the packages install (not a pyenv one earlier on the PATH)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  eyeplant_require(pybind11 "pybind11-dev python3-dev" CONFIG)
  add_subdirectory(python)
endif()

# Installed: the programs, the DDS configurations where the programs find them (core/common/data_dir.hpp), the
# systemd unit, the CMake package (core/CMakeLists.txt) and the Python module (python/).
include(CMakePackageConfigHelpers)
install(TARGETS eyeplant eyeplant-server eyeplant-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(FILES deploy/dds/loopback.xml deploy/dds/multihost.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/eyeplant/dds COMPONENT runtime)
install(FILES deploy/eyeplant-server.service DESTINATION lib/systemd/system COMPONENT runtime)
install(EXPORT eyeplantTargets NAMESPACE eyeplant:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eyeplant COMPONENT dev)
configure_package_config_file(cmake/eyeplantConfig.cmake.in ${CMAKE_BINARY_DIR}/eyeplantConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eyeplant)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/eyeplantConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/eyeplantConfig.cmake ${CMAKE_BINARY_DIR}/eyeplantConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/eyeplant COMPONENT dev)

# cpack -G DEB: one eyeplant_<version>_<arch>.deb for /usr, its dependencies found by dpkg-shlibdeps.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME eyeplant)
set(CPACK_PACKAGE_CONTACT "eyeplant developers <eyeplant@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulation, planning and DDS service of a six-cable robotic eye (built for ${EYEPLANT_ISA_LEVEL})")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, gnuplot-nox, libjs-three")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The package is this build tree's objects, of its one instruction-set level: cpack says so when that level is above
# the baseline (auto on a v3 host), as configuring does, instead of shipping a v3 .deb silently.
configure_file(cmake/cpack_isa_notice.cmake.in ${CMAKE_BINARY_DIR}/cpack_isa_notice.cmake @ONLY)
set(CPACK_PRE_BUILD_SCRIPTS ${CMAKE_BINARY_DIR}/cpack_isa_notice.cmake)
include(CPack)

if(EYEPLANT_BUILD_TESTS)
  enable_testing()
  eyeplant_require(GTest "libgtest-dev libgmock-dev")
  eyeplant_require(benchmark libbenchmark-dev)
  add_subdirectory(tests)
endif()
