# `flail doe`: its own library so tests/doe can drive the command without the full binary.
add_library(flail_doe_cmd STATIC cmd_doe.cpp)
target_include_directories(flail_doe_cmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flail_doe_cmd PUBLIC flail_doe CLI11::CLI11 fmt::fmt PRIVATE flail_warnings)

# `flail plant`: likewise for tests/plant.
add_library(flail_plant_cmd STATIC cmd_plant.cpp)
target_include_directories(flail_plant_cmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flail_plant_cmd PUBLIC flail_core CLI11::CLI11 fmt::fmt PRIVATE flail_warnings)

# `flail calibrate`: campaigns of virtual calibration experiments.
add_library(flail_calibrate_cmd STATIC cmd_calibrate.cpp)
target_include_directories(flail_calibrate_cmd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flail_calibrate_cmd PUBLIC flail_calib CLI11::CLI11 fmt::fmt PRIVATE flail_warnings)

add_executable(flail main.cpp)
target_link_libraries(flail PRIVATE flail_core flail_doe_cmd flail_plant_cmd flail_calibrate_cmd CLI11::CLI11 flail_warnings)
set_target_properties(flail PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
