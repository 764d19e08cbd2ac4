# Bond law, bond types and time step, rigid multi-sphere bodies (issue 4). Fast (< 10 s).
add_executable(bond_tests test_shape_cache.cpp test_parallel_bond.cpp test_bond_chain.cpp test_bond_types.cpp
               test_mass_properties.cpp test_rigid_body.cpp)
target_link_libraries(bond_tests PRIVATE flail_core GTest::gtest_main flail_warnings)
gtest_discover_tests(bond_tests PROPERTIES LABELS bond)
