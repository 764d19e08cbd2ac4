# Geometry tests: meshes, STL I/O, primitives, sphere-triangle contact, triangle binning.
add_executable(geometry_tests
  test_mesh.cpp
  test_stl.cpp
  test_triangle_contact.cpp
  test_primitives.cpp
  test_mesh_grid.cpp
  test_sphere_fill.cpp)
target_link_libraries(geometry_tests PRIVATE flail_core GTest::gtest_main flail_warnings)
target_compile_definitions(geometry_tests PRIVATE FLAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive LABELS geometry)
