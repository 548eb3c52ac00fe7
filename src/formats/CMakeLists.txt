# The formats layer: the robot as MJCF and URDF text (biped9 export), above model, below cli.
# Text generation only: it links no MuJoCo nor urdfdom (the tests check the files with them).
add_library(biped9_formats STATIC body_tree.cpp mjcf.cpp urdf.cpp)
target_include_directories(biped9_formats PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_formats PUBLIC biped9_model PRIVATE biped9_warnings)
