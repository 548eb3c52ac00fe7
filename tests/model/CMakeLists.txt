add_executable(biped9_model_tests
  test_torso.cpp test_kinematics.cpp test_mass_matrix.cpp test_coriolis.cpp test_gravity.cpp
  test_contact_jacobian.cpp test_dynamics.cpp test_flight.cpp test_sin_cos.cpp
  test_centroidal.cpp test_zmp.cpp)
target_include_directories(biped9_model_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_model_tests PRIVATE biped9_model Boost::headers GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_model_tests)

# Its own binary: support/allocation_counter.hpp replaces operator new and interposes malloc.
add_executable(biped9_model_alloc_tests test_no_allocation.cpp)
target_include_directories(biped9_model_alloc_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_model_alloc_tests PRIVATE biped9_model GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_model_alloc_tests)
