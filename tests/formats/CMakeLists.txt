# The exported files read by their own tools: the MJCF by MuJoCo (libmujoco-dev), against
# biped9's terms; the URDF by urdfdom's check_urdf (liburdfdom-tools). The files read back
# (test_read.cpp), and runs with them as --robot byte for byte (round_trip.sh).
# MuJoCo: the target biped9_mujoco (src/mujoco_engine, found by hand there).
add_executable(biped9_formats_tests test_mjcf_mujoco.cpp test_read.cpp)
target_include_directories(biped9_formats_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_formats_tests PRIVATE biped9_formats biped9_mujoco
                      GTest::gtest_main biped9_warnings)
biped9_add_test_suites(biped9_formats_tests)
add_test(NAME export_check_urdf
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_urdf.sh $<TARGET_FILE:biped9>
                 ${PROJECT_SOURCE_DIR}/assets/robots/table2.json)
# JSON → export → --robot: the same bytes of every run. Release builds only: sanitized, its 48
# runs took 82 s of wall time, and the readers it goes through run sanitized in test_read.cpp.
if(NOT BIPED9_SANITIZE)
  add_test(NAME export_round_trip
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.sh $<TARGET_FILE:biped9>
                   ${PROJECT_SOURCE_DIR}/assets/robots/table2.json)
  set_tests_properties(export_round_trip PROPERTIES TIMEOUT 300)
endif()
