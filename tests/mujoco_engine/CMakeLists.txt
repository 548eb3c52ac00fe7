add_executable(biped9_mujoco_engine_tests test_engine.cpp)
target_include_directories(biped9_mujoco_engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_mujoco_engine_tests PRIVATE biped9_mujoco_engine biped9_sim
                      GTest::gtest_main biped9_warnings)
biped9_add_test_suites(biped9_mujoco_engine_tests)
