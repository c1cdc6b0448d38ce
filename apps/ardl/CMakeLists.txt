# ardl: the command-line program (subcommands demo, info, check and identify). Needs ardl::sim
# for the demo, Debian's libcsv and nlohmann-json for identify.
find_path(ARDL_CLI11_INCLUDE CLI/CLI.hpp REQUIRED)
find_path(ARDL_LIBCSV_INCLUDE csv.h REQUIRED)
find_library(ARDL_LIBCSV csv REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The options and their checks, apart from what runs them: the program, the parser's tests and
# its fuzzer (tests/fuzz) link this.
add_library(ardl_command_line STATIC command_line.cpp installed_files.cpp)
target_include_directories(ardl_command_line PUBLIC ${ARDL_CLI11_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ardl_command_line PUBLIC ardl::ardl)
target_compile_options(ardl_command_line PRIVATE -Wall -Wextra)
target_compile_definitions(ardl_command_line PRIVATE
  ARDL_DEFAULT_URDF="${ARDL_MODEL_DIR}/kuka_lwr4.urdf"
  ARDL_DEFAULT_MJCF="${ARDL_MODEL_DIR}/kuka_lwr4.xml"
  ARDL_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/python/ardl/plot.py")
# The CSV reader of `ardl identify`, apart so that its fuzzer (tests/fuzz) links it alone.
add_library(ardl_trajectory_csv STATIC trajectory_csv.cpp)
target_include_directories(ardl_trajectory_csv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${ARDL_LIBCSV_INCLUDE})
target_link_libraries(ardl_trajectory_csv PUBLIC ardl::ardl PRIVATE ${ARDL_LIBCSV})
target_compile_options(ardl_trajectory_csv PRIVATE -Wall -Wextra)

# `ardl identify` (the program and its tests link it).
add_library(ardl_identify_command STATIC identify_command.cpp identified_urdf.cpp)
target_link_libraries(ardl_identify_command PUBLIC ardl_command_line ardl_trajectory_csv
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::TINYXML2)
target_compile_options(ardl_identify_command PRIVATE -Wall -Wextra)

add_executable(ardl_cli main.cpp demo_command.cpp info_command.cpp check_command.cpp)
set_target_properties(ardl_cli PROPERTIES OUTPUT_NAME ardl)
target_link_libraries(ardl_cli PRIVATE ardl_command_line ardl_identify_command ardl::ardl ardl::sim)
target_compile_options(ardl_cli PRIVATE -Wall -Wextra)
# Installed, the program finds libardl in <prefix>/<libdir> and its data in <prefix>/share/ardl
# (installed_files.hpp).
file(RELATIVE_PATH ARDL_BIN_TO_LIB /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(ardl_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${ARDL_BIN_TO_LIB}")
install(TARGETS ardl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/python/ardl/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/ardl)
if(ARDL_BUILD_TESTS)
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME ardl_command COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/apps/test_ardl_command.py
           $<TARGET_FILE:ardl_cli> ${CMAKE_BINARY_DIR}/ardl_command_test)
  set_tests_properties(ardl_command PROPERTIES TIMEOUT 600 COST 40)
  add_test(NAME long_run_60s COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/apps/test_long_run.py
           $<TARGET_FILE:ardl_cli> ${CMAKE_BINARY_DIR}/long_run_60s)
  set_tests_properties(long_run_60s PROPERTIES TIMEOUT 600 COST 60)
endif()
