cmake_minimum_required(VERSION 3.25)
project(biped9 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIPED9_WERROR "Treat warnings as errors" OFF)
option(BIPED9_BUILD_TESTS "Build the tests and biped9_bench" ON)

option(BIPED9_BUILD_BENCH "Build biped9_bench (with BIPED9_BUILD_TESTS)" ON)
option(BIPED9_SANITIZE "Build everything with AddressSanitizer and UBSan (preset asan)" OFF)
option(BIPED9_FUZZ "Also build the libFuzzer targets of tests/fuzz (clang, with BIPED9_SANITIZE)"
       OFF)
# Sanitizers apply to every target, libraries included, so that a bad access in one is caught
# wherever it happens.
if(BIPED9_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BIPED9_FUZZ AND (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT BIPED9_SANITIZE))
  message(FATAL_ERROR "BIPED9_FUZZ needs clang and BIPED9_SANITIZE (preset asan)")
endif()
# With BIPED9_FUZZ the targets given, the code the fuzzers explore (the input parsers and the
# gait planner), carry the fuzzers' coverage counters, in the same build as the sanitized suite;
# the simulation kernels do not, where counters made the sanitized suite half again as slow.
function(biped9_fuzz_coverage)
  if(BIPED9_FUZZ)
    foreach(target IN LISTS ARGN)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
  endif()
endfunction()

add_library(biped9_warnings INTERFACE)
target_compile_options(biped9_warnings INTERFACE -Wall -Wextra $<$<BOOL:${BIPED9_WERROR}>:-Werror>)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.11 REQUIRED)

# The Python module (src/python), built wherever pybind11, Python's headers and NumPy are found:
# Debian's /usr/bin/python3 by default (whose packages python3-dev, pybind11-dev and
# python3-numpy these are), not another python3 that comes first on PATH. Its libraries are
# linked into a shared object, so everything is compiled position-independent, without semantic
# interposition (the code the executable gets is then that of -fPIE). Sanitized builds leave it
# out: Python itself would have to load the sanitizers' runtime first.
option(BIPED9_PYTHON "Build the Python module when pybind11, Python and NumPy are found" ON)
if(BIPED9_PYTHON AND NOT BIPED9_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(BIPED9_WITH_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  else()
    message(STATUS "biped9: no Python module (needs python3-dev, python3-numpy, pybind11-dev)")
  endif()
endif()

set(BIPED9_ASSETS_DIR ${CMAKE_SOURCE_DIR}/assets)
include(GNUInstallDirs)

add_subdirectory(src/model)
add_subdirectory(src/io)
add_subdirectory(src/formats)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/mujoco_engine)
add_subdirectory(src/ragdoll)
add_subdirectory(src/render)
add_subdirectory(src/report)
add_subdirectory(src/sweep)
add_subdirectory(src/cli)
if(BIPED9_WITH_PYTHON)
  add_subdirectory(src/python)
endif()
# Sanitized, the code the tests spend their time in (model, sim, ragdoll) is compiled to run fast,
# the rest to compile fast. Eigen's small-matrix functions are EIGEN_STRONG_INLINE, plain `inline`
# for clang: once ASan has instrumented them most stay calls, each with its own checked
# (use-after-return: fake) stack frame. Forced inline there, the sanitized simulation runs 3 to 4
# times as fast (the walk 0.83 -> 0.23 s of CPU); every memory access left after inlining is
# checked as before. Elsewhere it only slows the compiler: the model tests' batch (at -O0,
# tests/CMakeLists.txt) took 67 s to compile instead of 16, the report's identities.cpp 25 s
# instead of 16. And since UBSan's checks are inserted before clang inlines, the same code has a
# higher inline threshold (the sanitized walk 1.5 times faster).
if(BIPED9_SANITIZE)
  foreach(hot biped9_model biped9_control_plan biped9_control biped9_sim_input biped9_sim biped9_ragdoll)
    target_compile_definitions(${hot}
                               PRIVATE "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      target_compile_options(${hot} PRIVATE "SHELL:-mllvm -inline-threshold=600")
    endif()
  endforeach()
endif()

# cmake --install: the executable (src/cli) and the shipped robot, scenario and sweep files, under
# share/biped9 for users to run and copy (the executable needs none of them: the built-in robot and
# scenarios are compiled in). CPack's DEB generator packs the same tree (cpack -G DEB in build/).
install(DIRECTORY assets/robots assets/scenarios assets/sweeps
        DESTINATION ${CMAKE_INSTALL_DATADIR}/biped9)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME biped9)
set(CPACK_PACKAGE_CONTACT "biped9 maintainers <biped9@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "dynamics of a 9-DOF planar biped: model, hybrid simulator, Box2D comparison, report")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries linked are found by dpkg-shlibdeps; what is opened at run time is named:
# the font (render/font.cpp), Mesa's llvmpipe driver, and per OpenGL backend built libOSMesa
# (opened by its SONAME, render/gl_context.cpp) or Mesa's EGL vendor library.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libgl1-mesa-dri")
if(osmesa IN_LIST BIPED9_GL_BACKENDS)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libosmesa6")
endif()
if(egl IN_LIST BIPED9_GL_BACKENDS)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", libegl-mesa0")
endif()
include(CPack)

if(BIPED9_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIPED9_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
