add_executable(biped9 main.cpp args.cpp robot_option.cpp output_paths.cpp cmd_model.cpp cmd_simulate.cpp
               cmd_compare.cpp cmd_compare_mujoco.cpp image_options.cpp cmd_render.cpp cmd_plot.cpp cmd_report.cpp
               interrupt.cpp output_paths.cpp cmd_sweep.cpp cmd_push_recovery.cpp cmd_export.cpp)
target_include_directories(biped9 PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9 PRIVATE biped9_sim biped9_ragdoll biped9_render biped9_report biped9_sweep
                      biped9_formats biped9_mujoco_engine Boost::program_options biped9_warnings)
install(TARGETS biped9 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
