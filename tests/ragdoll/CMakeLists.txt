find_package(box2d 2.4 REQUIRED)
add_executable(biped9_ragdoll_tests test_body_map.cpp test_ragdoll.cpp test_compare.cpp
               test_gait_compare.cpp)
target_include_directories(biped9_ragdoll_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_ragdoll_tests PRIVATE biped9_ragdoll box2d::box2d GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_ragdoll_tests)
