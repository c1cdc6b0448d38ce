# libFuzzer targets (ARDL_BUILD_FUZZERS=ON, Clang): configure the whole build with
# -fsanitize=fuzzer-no-link (coverage) and the sanitizers, as scripts/run_sanitizer_tests.sh does.
foreach(target fuzz_urdf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ardl::ardl)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The command line's parser (needs the apps: ARDL_BUILD_APPS).
if(TARGET ardl_command_line)
  add_executable(fuzz_command_line fuzz_command_line.cpp)
  target_include_directories(fuzz_command_line PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(fuzz_command_line PRIVATE ardl_command_line)
  target_compile_options(fuzz_command_line PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_command_line PRIVATE -fsanitize=fuzzer)
endif()

# The CSV reader of `ardl identify` (needs the apps).
if(TARGET ardl_trajectory_csv)
  add_executable(fuzz_trajectory_csv fuzz_trajectory_csv.cpp)
  target_link_libraries(fuzz_trajectory_csv PRIVATE ardl_trajectory_csv)
  target_compile_definitions(fuzz_trajectory_csv PRIVATE ARDL_FUZZ_URDF="${ARDL_MODEL_DIR}/kuka_lwr4.urdf")
  target_compile_options(fuzz_trajectory_csv PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_trajectory_csv PRIVATE -fsanitize=fuzzer)
endif()
