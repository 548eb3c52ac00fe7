# The control layer's tests: the planner's and controller's algorithms, driven by plans of the
# built-in scenarios (so they link the simulator that reads them).
add_executable(biped9_control_tests test_controller.cpp test_capture_point.cpp test_qp.cpp
                                    test_wrench_distribution.cpp)
target_include_directories(biped9_control_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(biped9_control_tests PRIVATE BIPED9_ASSETS="${BIPED9_ASSETS_DIR}")
target_link_libraries(biped9_control_tests PRIVATE biped9_sim GTest::gtest_main biped9_warnings)
biped9_add_test_suites(biped9_control_tests)
