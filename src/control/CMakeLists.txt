# The control layer: above model, Eigen only.
add_library(biped9_control STATIC qp.cpp wrench_distribution.cpp)
target_include_directories(biped9_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_control PUBLIC biped9_model Eigen3::Eigen PRIVATE biped9_warnings)
