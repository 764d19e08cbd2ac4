# Three tiers, mirroring src/: unit (laws against analytic values), verification
# (scenarios with analytic targets), cli (exit codes, messages, run folder).
function(flail_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE flail_core GTest::gtest_main flail_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE FLAIL_BINARY="$<TARGET_FILE:flail>"
                             FLAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Passive waiting: ctest runs tests side by side, and spinning OpenMP threads of one test
  # would take the cores from the others (README "Threads on a busy machine").
  # Labelled by folder (unit_tests: unit): the sanitizer presets pick tests by label.
  string(REGEX REPLACE "_tests$" "" label ${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive LABELS ${label})
endfunction()

flail_test(unit_tests unit/test_material.cpp unit/test_hertz_mindlin.cpp unit/test_linear_spring.cpp unit/test_rolling.cpp
           unit/test_neighbour.cpp unit/test_scenario.cpp unit/test_fill.cpp unit/test_progress.cpp
           unit/test_scenario_keys.cpp unit/test_passes.cpp)
flail_test(verification_tests verification/test_impact.cpp verification/test_rolling_sliding.cpp
           verification/test_energy.cpp verification/test_determinism.cpp verification/test_meshes.cpp verification/test_rigid_loop.cpp
           verification/test_bonds_loop.cpp verification/test_stability.cpp verification/test_rebuild.cpp)
flail_test(cli_tests cli/test_cli.cpp cli/test_checkpoint.cpp)
add_dependencies(cli_tests flail)
flail_test(thresh_tests thresh/test_threshing.cpp)
add_dependencies(thresh_tests flail)
# The size limits on src/ (files of at most 800 lines, functions of at most 120).
flail_test(layers_tests layers/test_source_size.cpp)

add_subdirectory(doe)
foreach(dir geometry bond plant calib regression)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The installed package: `cmake --install` into a fresh prefix, then a project outside the
# tree finds it with find_package(flail) and settles 100 spheres through the library API
# (tests/install/consumer/settle100.cpp checks the result). Release tree only (label install).
add_test(NAME Install.AnOutsideProjectFindsTheInstalledLibraryAndSettles100Spheres
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
set_tests_properties(Install.AnOutsideProjectFindsTheInstalledLibraryAndSettles100Spheres PROPERTIES LABELS install TIMEOUT 900)

# The layering the build enforces (src/flail/CMakeLists.txt, cmake/check_layers.cmake): an
# include against it fails the check, naming file, line and layers; the tree passes it.
get_property(flail_layer_rules GLOBAL PROPERTY FLAIL_LAYER_RULES)
add_test(NAME Layers.AnIncludeAgainstTheLayeringFailsTheBuildsCheck
         COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake -DROOT=${PROJECT_SOURCE_DIR}/src/flail
                 "-DRULES=${flail_layer_rules}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers-test -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/run.cmake)
set_tests_properties(Layers.AnIncludeAgainstTheLayeringFailsTheBuildsCheck PROPERTIES LABELS layers TIMEOUT 120)
