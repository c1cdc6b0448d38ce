find_package(GTest REQUIRED)
# Debian's mujoco CMake target names a non-existent include folder (libqhull_r): link the
# library directly instead.
find_library(ARDL_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(ARDL_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Benchmark chains of LWR IV arms, generated into the build tree (non-degenerate junction).
set(ARDL_CHAIN_DIR ${CMAKE_BINARY_DIR}/chains)
set(chain_files)
foreach(arms 3 29)
  set(out ${ARDL_CHAIN_DIR}/kuka_lwr4_chain${arms}.urdf)
  add_custom_command(OUTPUT ${out}
    COMMAND ${Python3_EXECUTABLE} ${ARDL_MODEL_DIR}/tools/make_robot_models.py lwr4-chain
            ${ARDL_CHAIN_DIR} --arms ${arms} --twist 90 --bend 30 > /dev/null
    DEPENDS ${ARDL_MODEL_DIR}/tools/make_robot_models.py
    COMMENT "Generating the ${arms}-arm LWR IV chain")
  list(APPEND chain_files ${out})
endforeach()
add_custom_target(ardl_test_chains DEPENDS ${chain_files})

add_library(ardl_test_support STATIC support/random_robot.cpp support/mujoco_oracle.cpp)
target_link_libraries(ardl_test_support PUBLIC ardl::ardl GTest::gmock GTest::gtest ${ARDL_MUJOCO_LIBRARY})
target_include_directories(ardl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${ARDL_MUJOCO_INCLUDE})
target_compile_definitions(ardl_test_support PUBLIC
  ARDL_MODEL_DIR="${ARDL_MODEL_DIR}" ARDL_CHAIN_DIR="${ARDL_CHAIN_DIR}"
  ARDL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(ardl_test_support ardl_test_chains)

set(ARDL_TEST_SOURCES
  unit/test_spatial.cpp
  unit/test_inertial_parameters.cpp
  unit/test_model_builder.cpp
  unit/test_joint_model.cpp
  unit/test_configuration.cpp
  unit/test_into_forms.cpp
  unit/test_urdf.cpp
  unit/test_urdf_corpus.cpp
  unit/test_kinematics.cpp
  unit/test_dynamics_identities.cpp
  unit/test_dynamics_derivatives.cpp
  unit/test_mass_matrix_base_frame.cpp
  unit/test_coriolis_base_frame.cpp
  unit/test_forward_dynamics_fast.cpp
  unit/test_inverse_dynamics_fast.cpp
  unit/test_planar_2r.cpp
  unit/test_bad_input.cpp
  unit/test_regressors.cpp
  unit/test_lane_sincos.cpp
  unit/test_regressor_entries.cpp
  unit/test_base_parameters.cpp
  unit/test_filtered_regressor.cpp
  unit/test_controllers.cpp
  unit/test_controller_api.cpp
  unit/test_semi_parametric_controller.cpp
  unit/test_gain_kernels.cpp
  unit/test_rotation.cpp
  unit/test_pose_exp.cpp
  unit/test_floating_base.cpp
  unit/test_fuzz_regressions.cpp
  unit/test_api_input_table.cpp
  unit/test_physical_identification.cpp
  unit/test_filtered_identification_uncertainty.cpp
  unit/test_numerical_edge_cases.cpp
  oracle/test_vs_mujoco.cpp
)
add_executable(ardl_tests ${ARDL_TEST_SOURCES})
# Internal kernels inlined into the library: test them with the library's instruction set.
if(ARDL_NATIVE)
  set_source_files_properties(unit/test_lane_sincos.cpp unit/test_regressor_entries.cpp
                              unit/test_gain_kernels.cpp
                              PROPERTIES COMPILE_OPTIONS -march=native)
endif()
target_link_libraries(ardl_tests PRIVATE ardl_test_support GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(ardl_tests DISCOVERY_TIMEOUT 60)

# Threads sharing one model (its own executable: the ThreadSanitizer run builds only this).
find_package(Threads REQUIRED)
add_executable(ardl_thread_tests unit/test_shared_model.cpp)
target_link_libraries(ardl_thread_tests PRIVATE ardl_test_support GTest::gtest_main Threads::Threads)
gtest_discover_tests(ardl_thread_tests DISCOVERY_TIMEOUT 60)

# The real-time path must not allocate: malloc is interposed in this executable only.
add_executable(ardl_no_allocation_tests unit/test_no_allocation.cpp)
target_link_libraries(ardl_no_allocation_tests PRIVATE ardl_test_support GTest::gtest_main)
gtest_discover_tests(ardl_no_allocation_tests DISCOVERY_TIMEOUT 60)

# The residual learners (RBF network, Sobol' sequence); malloc is interposed here too (the
# no-allocation tests of predict and learn).
add_executable(ardl_learning_tests unit/test_rbf_network.cpp unit/test_sobol_sequence.cpp)
target_link_libraries(ardl_learning_tests PRIVATE ardl_test_support GTest::gtest_main)
gtest_discover_tests(ardl_learning_tests DISCOVERY_TIMEOUT 60)
# The Gaussian mixture (learning/): its own executable, with malloc interposed for the
# no-allocation checks.
add_executable(ardl_gmm_tests unit/test_gaussian_mixture.cpp)
target_link_libraries(ardl_gmm_tests PRIVATE ardl_test_support GTest::gtest_main)
gtest_discover_tests(ardl_gmm_tests DISCOVERY_TIMEOUT 60)

# The layers of the library: no folder of include/ardl/ or src/ includes one above it.
add_test(NAME architecture_layers
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
          ${CMAKE_SOURCE_DIR})

# A consumer project built against the installed package (CMake and pkg-config), without
# -march=native, run against a library built with whatever flags this build uses.
add_test(NAME packaging_consumer
  COMMAND ${CMAKE_COMMAND}
    -DARDL_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/packaging/consumer
    -DWORK_DIR=${CMAKE_BINARY_DIR}/packaging
    -DMODEL_FILE=${ARDL_MODEL_DIR}/kuka_lwr4.urdf
    -DVERSION=${PROJECT_VERSION}
    -DWITH_PROGRAM=$<TARGET_EXISTS:ardl_cli>
    -DWITH_PYTHON=$<TARGET_EXISTS:ardl_python>
    -DPYTHON=/usr/bin/python3
    -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_consumer.cmake)
set_tests_properties(packaging_consumer PROPERTIES TIMEOUT 600)

# KDL (Debian's Orocos KDL, loaded in isolation: see bench/kdl_peer.hpp) as a second oracle.
include(${CMAKE_SOURCE_DIR}/bench/kdl_peer.cmake)
add_executable(ardl_kdl_oracle_tests oracle/test_vs_kdl.cpp)
target_link_libraries(ardl_kdl_oracle_tests PRIVATE ardl::ardl ardl_kdl_peer GTest::gtest_main)
target_compile_definitions(ardl_kdl_oracle_tests PRIVATE
  ARDL_MODEL_DIR="${ARDL_MODEL_DIR}"
  ARDL_KDL_ORACLE_CHAIN_URDF="${ARDL_CHAIN_DIR}/kuka_lwr4_chain3.urdf")
add_dependencies(ardl_kdl_oracle_tests ardl_test_chains)
gtest_discover_tests(ardl_kdl_oracle_tests DISCOVERY_TIMEOUT 60)

# ardl::sim (MuJoCo simulation and the tracking experiment), with the library's option.
if(ARDL_BUILD_SIM)
  add_executable(ardl_sim_tests
    sim/test_simulation.cpp
    sim/test_mjcf_loader.cpp
    sim/test_trajectory.cpp
    sim/test_experiment.cpp
    sim/test_sim_no_allocation.cpp
    sim/test_adaptive_control_mujoco.cpp
    sim/test_semi_parametric_mujoco.cpp
    sim/test_floating_base_mujoco.cpp
    sim/test_floating_base_control.cpp
    oracle/test_identification_mujoco.cpp)
  target_link_libraries(ardl_sim_tests PRIVATE ardl::sim ardl_test_support GTest::gtest_main)
  target_compile_definitions(ardl_sim_tests PRIVATE ARDL_SIM_TEST_PYTHON="${Python3_EXECUTABLE}")
  # COST: CTest starts the tests of a parallel run in descending cost, and a fresh build has no
  # timings yet. The closed loops in MuJoCo take up to 40 s each under the sanitizers; started
  # first, they do not end the run alone.
  gtest_discover_tests(ardl_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 20)
endif()

# Every C++ block of the README and docs/ is a whole program, every Python block a whole script:
# built (C++) and run from the source folder (its paths are the ones a user has in a clone), as a
# user would copy them.
file(GLOB ARDL_DOC_PAGES ${CMAKE_SOURCE_DIR}/docs/*.md)
list(APPEND ARDL_DOC_PAGES ${CMAKE_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARDL_DOC_PAGES}
             ${CMAKE_CURRENT_SOURCE_DIR}/docs/extract_snippets.py)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/extract_snippets.py
          ${CMAKE_BINARY_DIR}/doc_snippets ${ARDL_DOC_PAGES}
  OUTPUT_VARIABLE ARDL_DOC_SNIPPETS RESULT_VARIABLE snippets_result ERROR_VARIABLE snippets_error)
if(NOT snippets_result EQUAL 0)
  message(FATAL_ERROR "docs: ${snippets_error}")
endif()
string(REPLACE "\n" ";" ARDL_DOC_SNIPPETS "${ARDL_DOC_SNIPPETS}")
foreach(line ${ARDL_DOC_SNIPPETS})
  if(line STREQUAL "")
    continue()
  endif()
  string(REPLACE " " ";" parts "${line}")
  list(GET parts 0 language)
  list(GET parts 1 snippet)
  if(language STREQUAL "cpp")
    add_executable(doc_${snippet} ${CMAKE_BINARY_DIR}/doc_snippets/${snippet}.cpp)
    target_link_libraries(doc_${snippet} PRIVATE ardl::ardl)
    if(ARDL_BUILD_SIM)  # snippets that load MJCF files or simulate
      target_link_libraries(doc_${snippet} PRIVATE ardl::sim)
    endif()
    add_test(NAME doc_snippet_${snippet} COMMAND doc_${snippet} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    if(ARDL_BUILD_SIM)  # some simulate for a minute under the sanitizers: started first (COST)
      set_tests_properties(doc_snippet_${snippet} PROPERTIES COST 70)
    endif()
  elseif(ARDL_BUILD_PYTHON)
    add_test(NAME doc_snippet_${snippet}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_BINARY_DIR}/doc_snippets/${snippet}.py
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(doc_snippet_${snippet} PROPERTIES ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH}")
  endif()
endforeach()

# Fuzzing (Clang's libFuzzer); the crashes it found are replayed by ardl_tests (FuzzRegressions).
option(ARDL_BUILD_FUZZERS "Build the libFuzzer targets (Clang only)" OFF)
if(ARDL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The command line's parser (apps/ardl/command_line.cpp) with the fuzzer's seeds and findings.
if(TARGET ardl_command_line)
  add_executable(ardl_command_line_tests apps/test_command_line.cpp)
  target_include_directories(ardl_command_line_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ardl_command_line_tests PRIVATE ardl_command_line GTest::gmock GTest::gtest_main)
  target_compile_definitions(ardl_command_line_tests PRIVATE
    ARDL_COMMAND_LINE_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/command_line")
  gtest_discover_tests(ardl_command_line_tests DISCOVERY_TIMEOUT 60)
endif()
# `ardl identify`: its CSV reader and the command on synthesised data.
if(TARGET ardl_identify_command)
  add_executable(ardl_identify_tests apps/test_identify.cpp)
  target_include_directories(ardl_identify_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  find_package(nlohmann_json 3 REQUIRED)
  target_link_libraries(ardl_identify_tests PRIVATE ardl_identify_command nlohmann_json::nlohmann_json
    GTest::gmock GTest::gtest_main)
  target_compile_definitions(ardl_identify_tests PRIVATE ARDL_MODEL_DIR="${ARDL_MODEL_DIR}")
  gtest_discover_tests(ardl_identify_tests DISCOVERY_TIMEOUT 60)
endif()

# The Python module (python/): its tests run against the build tree's package.
if(ARDL_BUILD_PYTHON)
  # pytest (Debian's python3-pytest) runs the unittest cases with per-test reports.
  add_test(NAME python_bindings
           COMMAND ${Python3_EXECUTABLE} -m pytest -v -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_bindings PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH};ARDL_MODEL_DIR=${ARDL_MODEL_DIR}")
endif()
if(ARDL_BUILD_PYTHON)
  add_test(NAME python_example_regressor_and_base_parameters
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/regressor_and_base_parameters.py)
  set_tests_properties(python_example_regressor_and_base_parameters PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH}" PASS_REGULAR_EXPRESSION "Y_b theta_b - Y theta\\|: +[0-9.]+e-1[0-9]")
endif()
if(ARDL_BUILD_PYTHON AND TARGET ardl::sim)
  add_test(NAME python_example_adaptive_control_in_mujoco
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/adaptive_control_in_mujoco.py
                   --phases 2 10 12 --plot ${CMAKE_BINARY_DIR}/python_example_joint1.png)
  set_tests_properties(python_example_adaptive_control_in_mujoco PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH}" PASS_REGULAR_EXPRESSION "plot: ")
  # Identification from a simulated run (inertial base parameters within 1 %), and `ardl identify`
  # on the run it writes: the program end to end, plot included.
  add_test(NAME python_example_identify_lwr_in_mujoco
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/examples/python/identify_lwr_in_mujoco.py
                   --seconds 12 --output ${CMAKE_BINARY_DIR}/python_example_identify)
  set_tests_properties(python_example_identify_lwr_in_mujoco PROPERTIES
    ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH}" FIXTURES_SETUP identify_run
    PASS_REGULAR_EXPRESSION "inertial base parameters: relative error 0\\.00[0-9]+\n.*plot: ")
  if(TARGET ardl_cli)
    add_test(NAME ardl_identify_on_simulated_run
             COMMAND $<TARGET_FILE:ardl_cli> identify ${CMAKE_BINARY_DIR}/python_example_identify/run.csv
                     --friction --coulomb-width 0.02 --weighted -o ${CMAKE_BINARY_DIR}/ardl_identify_run)
    set_tests_properties(ardl_identify_on_simulated_run PROPERTIES FIXTURES_REQUIRED identify_run
      FIXTURES_SETUP identify_output
      PASS_REGULAR_EXPRESSION "57 base parameters of 84.*converged.*identified.urdf.*fit.png")
    add_test(NAME ardl_identify_accuracy
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/apps/check_identify_accuracy.py
                     ${CMAKE_BINARY_DIR}/ardl_identify_run ${ARDL_MODEL_DIR}/kuka_lwr4.urdf)
    set_tests_properties(ardl_identify_accuracy PROPERTIES FIXTURES_REQUIRED identify_output
      ENVIRONMENT "PYTHONPATH=${ARDL_PYTHON_PATH}")
  endif()
endif()
