# The model layer: Eigen only. The robot, its terms and dynamics, its contact phases and the
# ground its toes meet.
add_library(biped9_model STATIC
  robot.cpp torso.cpp kinematics.cpp mass_matrix.cpp coriolis.cpp gravity.cpp
  contact_jacobian.cpp terms.cpp dynamics.cpp energy.cpp centroidal.cpp zmp.cpp sin_cos.cpp
  phase.cpp ground.cpp)
target_include_directories(biped9_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_model PUBLIC Eigen3::Eigen PRIVATE biped9_warnings)
# glibc's vector math library, for sin_cos.cpp's AVX2 path (part of libc6-dev).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(BIPED9_LIBMVEC mvec REQUIRED)
  target_link_libraries(biped9_model PRIVATE ${BIPED9_LIBMVEC})
endif()
