# The simulation layer: input files, integrators, contacts, phases, controller, scenarios.
find_package(ZLIB REQUIRED)  # CSV files read gzipped or not
add_library(biped9_sim STATIC
  json_fields.cpp robot_file.cpp csv.cpp
  ground.cpp phase.cpp ik.cpp reference.cpp gait.cpp controller.cpp impact.cpp hybrid_system.cpp simulator.cpp
  torso_sim.cpp scenario.cpp run.cpp checks.cpp)
target_include_directories(biped9_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_sim PUBLIC biped9_model nlohmann_json::nlohmann_json Boost::headers
                      PRIVATE ZLIB::ZLIB biped9_warnings)
