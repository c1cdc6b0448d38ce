# ardl: the command-line program (subcommands demo, info and check). Needs ardl::sim for the demo.
find_path(ARDL_CLI11_INCLUDE CLI/CLI.hpp REQUIRED)
# The options and their checks, apart from what runs them: the program, the parser's tests and
# its fuzzer (tests/fuzz) link this.
add_library(ardl_command_line STATIC command_line.cpp)
target_include_directories(ardl_command_line PUBLIC ${ARDL_CLI11_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ardl_command_line PUBLIC ardl::ardl)
target_compile_options(ardl_command_line PRIVATE -Wall -Wextra)
target_compile_definitions(ardl_command_line PRIVATE
  ARDL_DEFAULT_URDF="${ARDL_MODEL_DIR}/kuka_lwr4.urdf"
  ARDL_DEFAULT_MJCF="${ARDL_MODEL_DIR}/kuka_lwr4.xml")

add_executable(ardl_cli main.cpp demo_command.cpp info_command.cpp check_command.cpp)
set_target_properties(ardl_cli PROPERTIES OUTPUT_NAME ardl)
target_link_libraries(ardl_cli PRIVATE ardl_command_line ardl::ardl ardl::sim)
target_compile_options(ardl_cli PRIVATE -Wall -Wextra)
target_compile_definitions(ardl_cli PRIVATE
  ARDL_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_experiment.py")
install(TARGETS ardl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(ARDL_BUILD_TESTS)
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME ardl_command COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/apps/test_ardl_command.py
           $<TARGET_FILE:ardl_cli> ${CMAKE_BINARY_DIR}/ardl_command_test)
  set_tests_properties(ardl_command PROPERTIES TIMEOUT 600)
  add_test(NAME long_run_60s COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/apps/test_long_run.py
           $<TARGET_FILE:ardl_cli> ${CMAKE_BINARY_DIR}/long_run_60s)
  set_tests_properties(long_run_60s PROPERTIES TIMEOUT 600)
endif()
