# The simulation layer: robot and scenario files, integrators, contacts, phases, controller,
# scenarios and runs.
add_library(biped9_sim STATIC
  robot_file.cpp csv_schema.cpp flight_drift.cpp
  ground.cpp phase.cpp ik.cpp reference.cpp gait.cpp controller.cpp impact.cpp hybrid_system.cpp simulator.cpp
  torso_sim.cpp scenario_kind.cpp scenario.cpp run.cpp checks.cpp gait_phases.cpp gait_file.cpp)
target_include_directories(biped9_sim PUBLIC ${PROJECT_SOURCE_DIR}/src
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The scenario files compiled in (their text as it is, by stem), so that the built-ins that are
# their files (scenario_kind.cpp's table) need no assets folder.
file(GLOB BIPED9_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/scenarios/*.json)
set(BIPED9_BUILTIN_FILE_ENTRIES "")
foreach(file IN LISTS BIPED9_SCENARIO_FILES)
  get_filename_component(name ${file} NAME_WE)
  file(READ ${file} text)
  string(APPEND BIPED9_BUILTIN_FILE_ENTRIES "    {\"${name}\", R\"biped9(${text})biped9\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(builtin_files.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/builtin_files.hpp @ONLY)
target_link_libraries(biped9_sim PUBLIC biped9_model biped9_io nlohmann_json::nlohmann_json
                      Boost::headers PRIVATE biped9_warnings)
