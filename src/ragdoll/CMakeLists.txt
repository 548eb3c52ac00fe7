# The Box2D ragdoll layer: the equivalent ragdoll, the state mapping, the comparison engine.
find_package(box2d 2.4 REQUIRED)
add_library(biped9_ragdoll STATIC
  body_map.cpp ragdoll.cpp model_side.cpp control.cpp sim_replay.cpp weld_transient.cpp compare.cpp
  scenarios.cpp)
target_include_directories(biped9_ragdoll PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_ragdoll PUBLIC biped9_model biped9_sim PRIVATE box2d::box2d Boost::headers
                      biped9_warnings)
