add_executable(biped9_sim_tests test_ground.cpp test_ground_runs.cpp test_robot_file.cpp test_torso_sim.cpp test_gait.cpp test_impact.cpp test_csv_schema.cpp test_flight_drift.cpp
                                test_simulator.cpp test_scenario_file.cpp test_text_loaders.cpp test_pushes.cpp
                                test_gait_phases.cpp test_integrator.cpp test_push_recovery.cpp)
target_include_directories(biped9_sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(biped9_sim_tests PRIVATE BIPED9_ASSETS="${BIPED9_ASSETS_DIR}")
target_link_libraries(biped9_sim_tests PRIVATE biped9_sim nlohmann_json::nlohmann_json GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_sim_tests)

# Its own binary: it replaces operator new and interposes malloc to count heap allocations.
add_executable(biped9_sim_alloc_tests test_no_allocation.cpp)
target_include_directories(biped9_sim_alloc_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_sim_alloc_tests PRIVATE biped9_sim GTest::gtest_main biped9_warnings)
biped9_add_test_suites(biped9_sim_alloc_tests)

# Generated variants (tests/sim/variants.hpp): one test per gait kind and population.
add_executable(biped9_variant_tests test_variants.cpp)
target_include_directories(biped9_variant_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_variant_tests PRIVATE biped9_sim GTest::gtest_main biped9_warnings)
biped9_add_test_suites(biped9_variant_tests PROPERTIES TIMEOUT 900 COST 1000)  # the longest: started first
