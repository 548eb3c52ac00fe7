# libFuzzer targets (BIPED9_FUZZ=ON, clang): each feeds arbitrary bytes to one input parser,
# which must answer with a value or an InputError, never a crash, a leak or undefined behaviour.
foreach(target robot_file scenario csv mjcf urdf)
  add_executable(biped9_fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(biped9_fuzz_${target} PRIVATE biped9_sim biped9_formats biped9_warnings)
  biped9_fuzz_coverage(biped9_fuzz_${target})
  target_link_options(biped9_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
