find_package(benchmark REQUIRED)
add_executable(biped9_bench bench_model.cpp bench_control.cpp bench_sim.cpp bench_ragdoll.cpp
                            bench_render.cpp)
target_include_directories(biped9_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(biped9_bench PRIVATE biped9_model biped9_sim biped9_ragdoll
                      biped9_render benchmark::benchmark_main biped9_warnings)
