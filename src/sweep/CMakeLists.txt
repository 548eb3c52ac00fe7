# The sweep layer: a gait validated over many variants of its scenario and robot (README
# "biped9 sweep"). It runs sim (and the report's Box2D comparison with --box2d) per variant and
# writes report-like outputs with the report's JUnit, JSON and folder code: beside report, under cli.
find_package(Threads REQUIRED)

add_library(biped9_sweep STATIC spec.cpp variant_run.cpp rows.cpp outputs.cpp sweep.cpp merge.cpp)
target_include_directories(biped9_sweep PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_sweep PUBLIC biped9_sim biped9_report
                      PRIVATE Threads::Threads biped9_warnings)
