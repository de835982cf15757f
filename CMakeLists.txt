# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(divsep VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact lower and upper bounds on the number of pieces needed to separate a divisible polygon from an atomic one")

set(DIVSEP_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DIVSEP_TOP_LEVEL ON)
endif()

option(DIVSEP_BUILD_TOOLS "Build the divsep command line" ${DIVSEP_TOP_LEVEL})
option(DIVSEP_BUILD_EXAMPLES "Build the examples" ${DIVSEP_TOP_LEVEL})
option(DIVSEP_BUILD_TESTS "Build the tests (Catch2 v2)" ${DIVSEP_TOP_LEVEL})
option(DIVSEP_BUILD_BENCHMARKS "Build the benchmarks" ${DIVSEP_TOP_LEVEL})

if(DIVSEP_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL is template-heavy: unoptimised builds are both slow to run and not faster to compile.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(DIVSEP_TOP_LEVEL)
  find_program(DIVSEP_CCACHE ccache)
  if(DIVSEP_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${DIVSEP_CCACHE})
  endif()
endif()

# CGAL 5.5 is header-only; CGAL::CGAL brings GMP/MPFR and -frounding-math.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED) # the line walk runs on std::thread

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The library: header only.
add_library(divsep INTERFACE)
add_library(divsep::divsep ALIAS divsep)
target_include_directories(divsep INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(divsep INTERFACE cxx_std_17)
target_link_libraries(divsep INTERFACE CGAL::CGAL Threads::Threads)
# GLPK (through CGAL's GLPK_mixed_integer_program_traits) solves the LP whose dual certifies
# the LP lower bound; without it that bound is simply not offered.
find_package(GLPK QUIET)
include(CGAL_GLPK_support)
if(TARGET CGAL::GLPK_support)
  target_link_libraries(divsep INTERFACE CGAL::GLPK_support)
  set(DIVSEP_HAS_GLPK ON)
else()
  message(STATUS "GLPK not found: the certified LP lower bound is disabled")
endif()

# Install rules and a package config: find_package(divsep) then link divsep::divsep.
install(TARGETS divsep EXPORT divsepTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT divsepTargets NAMESPACE divsep:: DESTINATION ${CMAKE_INSTALL_DATADIR}/divsep/cmake)
configure_package_config_file(cmake/divsepConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/divsepConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/divsep/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/divsepConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/divsepConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/divsepConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_DATADIR}/divsep/cmake)

# Warnings for the project's own programs only; consumers of divsep::divsep never inherit them.
add_library(divsep_warnings INTERFACE)
target_compile_options(divsep_warnings INTERFACE -Wall -Wextra -Wshadow)

set(DIVSEP_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/examples/data)

# The floating-point baselines of the exactness benchmark, which the tests check too: never part
# of the library, never installed.
add_library(divsep_float_baselines INTERFACE)
target_include_directories(divsep_float_baselines INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/baselines)
target_link_libraries(divsep_float_baselines INTERFACE divsep)

# The manual: `cmake --build build --target doc` (the tests check it builds without a warning).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND AND DIVSEP_TOP_LEVEL)
  configure_file(doc/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/doc
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Building the manual with Doxygen into ${CMAKE_CURRENT_BINARY_DIR}/doc/html (warnings: doc/warnings.log)"
    VERBATIM)
endif()

if(DIVSEP_BUILD_TOOLS OR DIVSEP_BUILD_TESTS)
  add_subdirectory(tools)
endif()
if(DIVSEP_BUILD_EXAMPLES OR DIVSEP_BUILD_TESTS)
  add_subdirectory(examples)
endif()
if(DIVSEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(DIVSEP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
