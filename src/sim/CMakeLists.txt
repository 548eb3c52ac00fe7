# The simulation layer: robot and scenario files, integrators, contacts, phases, controller,
# scenarios and runs.
add_library(biped9_sim STATIC
  robot_file.cpp csv_schema.cpp flight_drift.cpp
  ground.cpp phase.cpp ik.cpp reference.cpp gait.cpp controller.cpp impact.cpp hybrid_system.cpp simulator.cpp
  torso_sim.cpp scenario.cpp run.cpp checks.cpp)
target_include_directories(biped9_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_sim PUBLIC biped9_model biped9_io nlohmann_json::nlohmann_json
                      Boost::headers PRIVATE biped9_warnings)
