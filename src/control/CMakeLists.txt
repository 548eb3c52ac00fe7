# The control layer, between model and the simulator: the gait planner (a scenario's phases
# compiled into a plan of references and footholds) and the gait controller (inverse dynamics with
# feedback on the plan's references and the capture point), and double support's wrench
# distribution as a small QP (qp: a dense convex QP solver; wrench_distribution). The planner is the objects of its own
# target, which the fuzzers explore (tests/fuzz) and which carries their coverage counters with
# BIPED9_FUZZ; the controller, a simulation kernel, does not.
add_library(biped9_control_plan OBJECT
  gait.cpp gait_phases.cpp gait_coherence.cpp ik.cpp reference.cpp)
add_library(biped9_control STATIC controller.cpp qp.cpp wrench_distribution.cpp)
biped9_fuzz_coverage(biped9_control_plan)
foreach(target biped9_control_plan biped9_control)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC biped9_model biped9_io PRIVATE biped9_warnings)
endforeach()
target_link_libraries(biped9_control PRIVATE biped9_control_plan)
