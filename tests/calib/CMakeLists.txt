# Calibration rigs and campaigns (issue 6): verification of each rig against analytic
# thresholds, the repose image method on synthetic cones, campaign files and the runner
# (resume, exit codes), and `flail calibrate` end to end; the threshing rig and the glume-bond
# campaign (docs/calibration.md §8).
add_executable(calib_tests test_rigs.cpp test_repose.cpp test_parts.cpp test_campaign.cpp test_threshing_campaign.cpp test_study.cpp test_study_results.cpp
                           test_settings_keys.cpp)
target_link_libraries(calib_tests PRIVATE flail_calib GTest::gtest_main flail_warnings)
target_include_directories(calib_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(calib_tests PRIVATE FLAIL_BINARY="$<TARGET_FILE:flail>" FLAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(calib_tests flail)
gtest_discover_tests(calib_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_WAIT_POLICY=passive LABELS calib)
