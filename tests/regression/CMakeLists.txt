# Regression tier: stored state digests (test_regression.cpp says how to regenerate them).
add_executable(regression_tests test_regression.cpp)
target_link_libraries(regression_tests PRIVATE flail_core GTest::gtest_main OpenMP::OpenMP_CXX flail_warnings)
target_compile_definitions(regression_tests PRIVATE FLAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(regression_tests PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)
