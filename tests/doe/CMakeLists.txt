# DOE tests. Reference values: reference/paper_reference.json, written by
# reference/compute_reference.py (statsmodels/scipy); no Python is needed at test time.
add_executable(flail_doe_tests
  test_support.hpp
  test_csv.cpp
  test_regression.cpp
  test_logistic.cpp
  test_rsm.cpp
  test_design.cpp
  test_optimise.cpp
  test_bayesopt.cpp
  test_bootstrap.cpp
)
target_compile_definitions(flail_doe_tests PRIVATE
  FLAIL_DOE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
target_link_libraries(flail_doe_tests PRIVATE flail_doe GTest::gtest_main flail_warnings)
gtest_discover_tests(flail_doe_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS doe)

# The `doe` command (library flail_doe_cmd, apps/flail) driven on its own.
add_executable(flail_doe_cli doe_cli_main.cpp)
target_link_libraries(flail_doe_cli PRIVATE flail_doe_cmd)

add_executable(flail_doe_cli_tests test_cli.cpp)
target_compile_definitions(flail_doe_cli_tests PRIVATE
  FLAIL_DOE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
target_link_libraries(flail_doe_cli_tests PRIVATE flail_doe_cmd GTest::gtest_main flail_warnings)
gtest_discover_tests(flail_doe_cli_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS doe)
