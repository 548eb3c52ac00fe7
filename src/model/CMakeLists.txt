# The model layer: Eigen only.
add_library(biped9_model STATIC
  robot.cpp torso.cpp kinematics.cpp mass_matrix.cpp coriolis.cpp gravity.cpp
  contact_jacobian.cpp terms.cpp dynamics.cpp energy.cpp)
target_include_directories(biped9_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_model PUBLIC Eigen3::Eigen PRIVATE biped9_warnings)
