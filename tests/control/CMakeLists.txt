add_executable(biped9_control_tests test_qp.cpp test_wrench_distribution.cpp)
target_include_directories(biped9_control_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_control_tests PRIVATE biped9_control GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_control_tests)
