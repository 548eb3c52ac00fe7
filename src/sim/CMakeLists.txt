# The simulation layer: robot, scenario and gait files, integrators, contacts, impacts, scenarios,
# runs and their checks, above the control layer. Its inputs (the robot, scenario and gait files)
# are the objects of their own target, the code the fuzzers explore (tests/fuzz), which carries
# their coverage counters with BIPED9_FUZZ.
add_library(biped9_sim_input OBJECT robot_file.cpp scenario_kind.cpp scenario.cpp gait_file.cpp)
add_library(biped9_sim STATIC
  csv_schema.cpp flight_drift.cpp push_loads.cpp push_recovery.cpp impact.cpp
  hybrid_system.cpp simulator.cpp torso_sim.cpp run.cpp run_options.cpp checks.cpp)
biped9_fuzz_coverage(biped9_sim_input)
foreach(target biped9_sim_input biped9_sim)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src
                             PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(${target} PUBLIC biped9_control biped9_model biped9_io biped9_formats nlohmann_json::nlohmann_json
                        Boost::headers PRIVATE biped9_warnings)
endforeach()
target_link_libraries(biped9_sim PRIVATE biped9_sim_input)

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
