# A project outside flail's tree that uses the installed library (tests/install/run.cmake
# builds it against `cmake --install`'s prefix): 100 spheres settle through the library API.
cmake_minimum_required(VERSION 3.25)
project(flail_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(flail 0.1 REQUIRED)
add_executable(settle100 settle100.cpp)
target_link_libraries(settle100 PRIVATE flail::core)
