cmake_minimum_required(VERSION 3.25)
project(flail VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLAIL_BUILD_TESTS "Build the test suite" ON)
option(FLAIL_BUILD_BENCH "Build the benchmarks" ON)
option(FLAIL_BUILD_FUZZ "Build the libFuzzer harnesses (clang; the sanitize preset)" OFF)

include(GNUInstallDirs)
find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED)
find_package(PNG REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # checkpoint checksums

# Warnings for our own code only.
add_library(flail_warnings INTERFACE)
# -Wno-missing-field-initializers: the key tables' rows are designated initialisers that leave
# out the fields they do not need on purpose (GCC 12 warns on each; the fields keep their
# defaults).
target_compile_options(flail_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)

# Bitwise determinism across thread counts needs no value-changing optimisations.
# -fno-math-errno changes no value: std::sqrt becomes the bare instruction, without the
# branch to the library call that sets errno for a negative argument (flail never reads errno).
add_compile_options($<$<CONFIG:Release>:-O3> -fno-fast-math -ffp-contract=off -fno-math-errno)

add_subdirectory(src/flail)
add_subdirectory(apps/flail)

# cmake --install: the flail command, the libraries, their headers and a CMake package, so
# another project can use the library: find_package(flail) and link flail::core (the DEM
# core), flail::doe (statistics), flail::calib (rigs and campaigns).
include(CMakePackageConfigHelpers)
get_property(FLAIL_WITH_MPI GLOBAL PROPERTY FLAIL_WITH_MPI)
if(NOT FLAIL_WITH_MPI)
  set(FLAIL_WITH_MPI OFF)
endif()
set_target_properties(flail_doe PROPERTIES EXPORT_NAME doe)
set_target_properties(flail_calib PROPERTIES EXPORT_NAME calib)
install(TARGETS flail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every layer's library (flail::sim, flail::io, ...; src/flail/CMakeLists.txt), flail::core
# (all of them up to app), flail::doe and flail::calib.
get_property(flail_layer_names GLOBAL PROPERTY FLAIL_LAYER_NAMES)
set(flail_installed flail_core)
foreach(name IN LISTS flail_layer_names)
  flail_layer_target(target ${name})
  list(APPEND flail_installed ${target})
endforeach()
install(TARGETS ${flail_installed} EXPORT flailTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/flail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/flail/io/default_scenario.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flail/io)
install(EXPORT flailTargets NAMESPACE flail:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flail)
configure_package_config_file(cmake/flailConfig.cmake.in ${PROJECT_BINARY_DIR}/flailConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flail)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flailConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flailConfig.cmake ${PROJECT_BINARY_DIR}/flailConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flail)

if(FLAIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(FLAIL_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FLAIL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
