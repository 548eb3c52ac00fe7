# The formats layer: the robot as MJCF and URDF text (biped9 export) and read back from them
# (--robot FILE.xml, FILE.urdf): above model and io, below sim. MJCF is read with tinyxml2, URDF
# with urdfdom; writing links neither, and no MuJoCo (the tests check the files with it). The
# readers carry the fuzzers' coverage counters with BIPED9_FUZZ (tests/fuzz).
find_package(tinyxml2 REQUIRED)
find_package(urdfdom REQUIRED)
add_library(biped9_formats STATIC
  body_tree.cpp mjcf.cpp urdf.cpp xml_read.cpp tree_robot.cpp mjcf_read.cpp urdf_read.cpp)
biped9_fuzz_coverage(biped9_formats)
target_include_directories(biped9_formats PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_formats PUBLIC biped9_model biped9_io
                      PRIVATE tinyxml2::tinyxml2 urdfdom::urdfdom_model Boost::headers biped9_warnings)
