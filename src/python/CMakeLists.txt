# The Python module biped9 (pybind11): build/python/biped9.<abi>.so with its type stubs
# biped9.pyi beside it, importable with PYTHONPATH=build/python, and installed by cmake --install
# under BIPED9_PYTHON_INSTALL_DIR.
pybind11_add_module(biped9_python MODULE module.cpp arrays.cpp robot.cpp run.cpp compare.cpp sweep.cpp
                    render.cpp)
set_target_properties(biped9_python PROPERTIES OUTPUT_NAME biped9
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(biped9_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(biped9_python PRIVATE biped9_sim biped9_render biped9_report biped9_sweep
                      biped9_warnings)
add_custom_command(TARGET biped9_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different
                           ${CMAKE_CURRENT_SOURCE_DIR}/biped9.pyi ${CMAKE_BINARY_DIR}/python/biped9.pyi
                   VERBATIM)

# Debian's Python finds modules in lib/python3.X/dist-packages under /usr and /usr/local alike.
set(BIPED9_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS biped9_python LIBRARY DESTINATION ${BIPED9_PYTHON_INSTALL_DIR})
install(FILES biped9.pyi DESTINATION ${BIPED9_PYTHON_INSTALL_DIR})
