# The MuJoCo engine layer: the robot exported to MJCF in memory and loaded by MuJoCo, the run's
# equations of motion checked in MuJoCo's terms, its flights integrated by MuJoCo. Above sim,
# below report and cli.
# Found by hand: Debian 12's mujocoConfig.cmake names qhull's headers, which libmujoco-dev does
# not depend on, and CMake refuses the imported target without them.
find_library(BIPED9_MUJOCO_LIBRARY mujoco REQUIRED)
find_path(BIPED9_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
add_library(biped9_mujoco INTERFACE)
target_include_directories(biped9_mujoco SYSTEM INTERFACE ${BIPED9_MUJOCO_INCLUDE})
target_link_libraries(biped9_mujoco INTERFACE ${BIPED9_MUJOCO_LIBRARY})
add_library(biped9_mujoco_engine STATIC mujoco_robot.cpp residual.cpp flight.cpp engine.cpp)
target_include_directories(biped9_mujoco_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_mujoco_engine PUBLIC biped9_model biped9_sim
                      PRIVATE biped9_formats biped9_mujoco biped9_warnings)
