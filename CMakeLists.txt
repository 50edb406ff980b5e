cmake_minimum_required(VERSION 3.20)
project(hvi VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only SPH library for hypervelocity impacts on spacecraft shielding")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Tests, examples and benchmarks only when hvi is the top-level project, so
# that add_subdirectory(hvi) in another code adds nothing but the target.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HVI_IS_TOP_LEVEL ON)
else()
  set(HVI_IS_TOP_LEVEL OFF)
endif()
option(HVI_BUILD_TESTS "Build the hvi test suite" ${HVI_IS_TOP_LEVEL})
option(HVI_BUILD_EXAMPLES "Build the hvi example programs" ${HVI_IS_TOP_LEVEL})
option(HVI_BUILD_BENCHMARKS "Build the hvi micro-benchmarks" ${HVI_IS_TOP_LEVEL})
option(HVI_OPENMP "Use OpenMP in examples/tests/benchmarks" ON)
option(HVI_FUZZ "Build libFuzzer targets of the text input formats (clang)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(Boost 1.71 REQUIRED)

add_library(hvi INTERFACE)
add_library(hvi::hvi ALIAS hvi)
target_compile_features(hvi INTERFACE cxx_std_20)
target_include_directories(hvi INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hvi INTERFACE Eigen3::Eigen nanoflann::nanoflann Boost::headers)

install(DIRECTORY include/hvi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hvi EXPORT hviTargets)
set(HVI_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/hvi)
install(EXPORT hviTargets NAMESPACE hvi:: DESTINATION ${HVI_CMAKE_DIR})
configure_package_config_file(cmake/hviConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hviConfig.cmake INSTALL_DESTINATION ${HVI_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hviConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/hviConfig.cmake ${PROJECT_BINARY_DIR}/hviConfigVersion.cmake
  DESTINATION ${HVI_CMAKE_DIR})

if(HVI_BUILD_TESTS OR HVI_BUILD_EXAMPLES OR HVI_BUILD_BENCHMARKS)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  if(HVI_OPENMP)
    find_package(OpenMP)
  endif()
  # Warnings for our own programs only (no global flags leak to consumers).
  add_library(hvi_dev INTERFACE)
  target_link_libraries(hvi_dev INTERFACE hvi::hvi)
  target_compile_options(hvi_dev INTERFACE -Wall -Wextra -Wpedantic)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(hvi_dev INTERFACE OpenMP::OpenMP_CXX)
  else()
    # Without OpenMP the solver's `#pragma omp` lines are ignored, by design.
    target_compile_options(hvi_dev INTERFACE -Wno-unknown-pragmas)
  endif()
endif()

if(HVI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HVI_BUILD_EXAMPLES)
  add_subdirectory(examples)
  # Long validation runs, never part of the tests: `cmake --build build --target
  # lassig_validation` runs tests/validation/lassig_report.py over the Laessig set at
  # lassig's defaults (the thesis' resolution; hours on 2 cores; it resumes from its
  # cache). Debian's /usr/bin/python3 has numpy and matplotlib.
  set(HVI_VALIDATION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy and matplotlib for tests/validation")
  add_custom_target(lassig_validation
    COMMAND ${HVI_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/validation/lassig_report.py
            --build-dir ${CMAKE_CURRENT_BINARY_DIR} --out ${CMAKE_CURRENT_SOURCE_DIR}/tests/validation/lassig
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "Laessig HB26 validation report (tests/validation/README.md)")
  add_dependencies(lassig_validation lassig)
endif()
if(HVI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
