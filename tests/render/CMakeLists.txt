find_package(PNG REQUIRED)
add_executable(biped9_render_tests
  test_painter.cpp test_text.cpp test_frame.cpp test_plot.cpp test_png.cpp test_ticks.cpp
  test_trajectory.cpp test_animation.cpp test_backends.cpp test_layout.cpp test_streaming.cpp)
target_include_directories(biped9_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_render_tests PRIVATE biped9_render PNG::PNG PkgConfig::WEBPDEMUX ZLIB::ZLIB GTest::gtest_main
                      biped9_warnings)
biped9_add_test_suites_per_backend(biped9_render_tests)
