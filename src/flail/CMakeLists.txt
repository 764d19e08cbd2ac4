# Core DEM library: one static library, sources grouped by layer (see ARCHITECTURE.md).
file(GLOB FLAIL_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/particles/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/material/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/neighbour/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bond/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rigid/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plant/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/thresh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/integrate/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/create/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_library(flail_core STATIC ${FLAIL_CORE_SOURCES})
# Headers from the source tree when building, from <prefix>/include once installed
# (cmake --install; find_package(flail): cmake/flailConfig.cmake.in).
target_include_directories(flail_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flail_core
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:flail_warnings> PkgConfig::XXHASH)

# Design of experiments and statistics (independent of the physics).
add_subdirectory(doe)
# Threshing reports draw their figures with the DOE library's gnuplot helper.
target_link_libraries(flail_core PUBLIC flail_doe)

# The default scenario is compiled in, so `flail run` needs no input file.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/default.yaml FLAIL_DEFAULT_SCENARIO)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/default.yaml)
configure_file(io/default_scenario.hpp.in ${PROJECT_BINARY_DIR}/generated/flail/io/default_scenario.hpp @ONLY)
target_include_directories(flail_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# Calibration rigs and campaigns (uses the core and the DOE library).
add_subdirectory(calib)
