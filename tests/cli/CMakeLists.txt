add_executable(biped9_cli_tests test_cmd_model.cpp test_cmd_simulate.cpp test_cmd_compare.cpp test_cmd_render.cpp
                                test_reproducible.cpp)
target_include_directories(biped9_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(biped9_cli_tests PRIVATE BIPED9_EXE="$<TARGET_FILE:biped9>"
                           BIPED9_ASSETS="${BIPED9_ASSETS_DIR}")
target_link_libraries(biped9_cli_tests PRIVATE biped9_model biped9_sim
                      nlohmann_json::nlohmann_json GTest::gtest_main biped9_warnings)
add_dependencies(biped9_cli_tests biped9)
gtest_discover_tests(biped9_cli_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
