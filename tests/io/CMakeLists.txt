add_executable(biped9_io_tests test_part_file.cpp test_output_folder.cpp test_csv.cpp test_json_fields.cpp)
target_include_directories(biped9_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_io_tests PRIVATE biped9_io ZLIB::ZLIB GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites(biped9_io_tests)
