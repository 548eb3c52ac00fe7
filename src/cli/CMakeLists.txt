add_executable(biped9 main.cpp args.cpp robot_option.cpp cmd_model.cpp cmd_simulate.cpp)
target_include_directories(biped9 PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9 PRIVATE biped9_sim Boost::program_options biped9_warnings)
