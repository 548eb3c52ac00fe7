add_executable(biped9_report_tests test_identities.cpp test_outputs.cpp test_baseline.cpp test_image_diff.cpp
                                   test_png_read.cpp test_box2d.cpp test_mujoco.cpp test_shared_renderer.cpp
                                   test_figures.cpp test_scenario_about.cpp test_gzip.cpp)
target_include_directories(biped9_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(biped9_report_tests PRIVATE BIPED9_ASSETS="${BIPED9_ASSETS_DIR}")
find_package(ZLIB REQUIRED)  # test_gzip.cpp: another inflate, and zlib's own deflate
target_link_libraries(biped9_report_tests PRIVATE biped9_report ZLIB::ZLIB GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites_per_backend(biped9_report_tests)
