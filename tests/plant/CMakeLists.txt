# Wheat plant (issue 5): builder, template file, scenario adapter, `flail plant` command.
# src/flail/plant/*.cpp are part of flail_core; the command library flail_plant_cmd is
# defined in apps/flail/CMakeLists.txt.

add_executable(flail_plant_cli plant_cli_main.cpp)
target_link_libraries(flail_plant_cli PRIVATE flail_plant_cmd)

add_executable(plant_tests test_plant.cpp test_template.cpp test_plant_cli.cpp test_plant_sim.cpp test_factory.cpp test_plant_drop.cpp
  test_cad_organs.cpp test_fill_cli.cpp)
target_link_libraries(plant_tests PRIVATE flail_core GTest::gtest_main flail_warnings)
target_compile_definitions(plant_tests PRIVATE FLAIL_PLANT_CLI="$<TARGET_FILE:flail_plant_cli>")
add_dependencies(plant_tests flail_plant_cli)
gtest_discover_tests(plant_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive LABELS plant)
