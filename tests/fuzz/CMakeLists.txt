# libFuzzer targets (ARDL_BUILD_FUZZERS=ON, Clang): configure the whole build with
# -fsanitize=fuzzer-no-link (coverage) and the sanitizers, as scripts/run_sanitizer_tests.sh does.
foreach(target fuzz_urdf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ardl::ardl)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
