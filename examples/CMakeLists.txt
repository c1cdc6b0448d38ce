# Small programs a newcomer copies from; the tests run each one.
add_executable(composite_adaptive composite_adaptive.cpp)
target_link_libraries(composite_adaptive PRIVATE ardl::ardl)
if(ARDL_BUILD_TESTS)
  # The example checks its own result (base-parameter error below 10 %) in its exit code.
  add_test(NAME example_composite_adaptive COMMAND composite_adaptive WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  # A minute under the sanitizers: started first in a parallel run (tests/CMakeLists.txt, COST).
  set_tests_properties(example_composite_adaptive PROPERTIES COST 50)
endif()
