# Benchmarks (ARDL_BUILD_BENCHMARKS=ON): ARDL against KDL on chains of KUKA LWR IV arms.
#
#   ardl_kdl_peer    static library: KDL behind a plain-double interface (kdl_peer.hpp), which
#                    loads ardl_kdl_peer_module (the KDL code: no -march=native, no ARDL Eigen
#                    settings) with dlopen, isolated from libardl.so's symbols (see kdl_peer.hpp).
#   ardl_pinocchio_peer  static library: Pinocchio behind a plain-double interface
#                    (pinocchio_peer.hpp), which loads ardl_pinocchio_peer_module (Pinocchio's
#                    code, built by Clang with -O3 -march=native as a separate CMake project,
#                    pinocchio_peer/) with dlopen. Only when find_package(pinocchio CONFIG)
#                    finds Pinocchio through CMAKE_PREFIX_PATH: see pinocchio_peer.cmake.
#   bench_dynamics   Google Benchmark binary (-O3, and -march=native when ARDL_NATIVE is ON).
#   bench_regressors Google Benchmark binary for the regressors (same flags; see its header).
#                    Both have Pinocchio rows when the Pinocchio peer is built.
#   bench_controllers Google Benchmark binary for one control tick of the controllers (chains of
#                    1, 4 and 29 arms: keep them in ARDL_BENCH_ARMS).
#   bench_learning   Google Benchmark binary for one step of the semi-parametric RBF network.
#   bench_gaussian_mixture one step (predict + transform + learn) of the semi-parametric Gaussian
#                    mixture at the LWR IV shapes (D = 28) with 10, 50 and 200 components.
#   bench_semi_parametric one control tick of SemiParametricController (RBF network, Gaussian
#                    mixture) on the LWR IV, composite adaptation alongside.
#   bench_floating_base a humanoid-like tree on a fixed, a six-joint and a floating root: RNEA,
#                    CRBA, ABA and the regressor; with ardl::sim also the MJCF models of the
#                    floating-base tests (tests/data/mjcf), floating and welded.
#   ardl_bench_chains  generates the chains into <build>/bench/models at build time.

find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

set(ARDL_BENCH_ARMS 1 2 4 8 15 20 29 CACHE STRING "Arm counts of the LWR IV chains to benchmark")
set(ARDL_BENCH_TWIST 90 CACHE STRING "Chain junction twist (degrees, make_robot_models.py --twist)")
set(ARDL_BENCH_BEND 30 CACHE STRING "Chain junction bend (degrees, make_robot_models.py --bend)")
if(EXISTS /usr/bin/python3)
  set(ARDL_BENCH_PYTHON_DEFAULT /usr/bin/python3)
else()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(ARDL_BENCH_PYTHON_DEFAULT ${Python3_EXECUTABLE})
endif()
set(ARDL_BENCH_PYTHON ${ARDL_BENCH_PYTHON_DEFAULT} CACHE FILEPATH "Python 3 for the model generator")

# ---- chains of N arms, generated at build time -------------------------------------------------
set(ARDL_BENCH_CHAIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/models)
set(ardl_bench_junction "--twist ${ARDL_BENCH_TWIST} --bend ${ARDL_BENCH_BEND}")
set(ardl_bench_generator ${ARDL_MODEL_DIR}/tools/make_robot_models.py)
set(ardl_bench_all_arms ${ARDL_BENCH_ARMS} 3)  # 3 arms: the oracle test's chain
list(REMOVE_DUPLICATES ardl_bench_all_arms)
set(ardl_bench_chain_files)
foreach(arms IN LISTS ardl_bench_all_arms)
  set(urdf ${ARDL_BENCH_CHAIN_DIR}/kuka_lwr4_chain${arms}.urdf)
  add_custom_command(
    OUTPUT ${urdf}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ARDL_BENCH_CHAIN_DIR}
    COMMAND ${ARDL_BENCH_PYTHON} ${ardl_bench_generator} lwr4-chain ${ARDL_BENCH_CHAIN_DIR}
            --arms ${arms} --twist ${ARDL_BENCH_TWIST} --bend ${ARDL_BENCH_BEND}
    DEPENDS ${ardl_bench_generator}
    COMMENT "Generating the ${arms}-arm LWR IV chain (${ardl_bench_junction})"
    VERBATIM)
  list(APPEND ardl_bench_chain_files ${urdf})
endforeach()
add_custom_target(ardl_bench_chains DEPENDS ${ardl_bench_chain_files})

include(${CMAKE_CURRENT_SOURCE_DIR}/kdl_peer.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/pinocchio_peer.cmake)  # sets ARDL_BENCH_HAVE_PINOCCHIO

set(ardl_bench_native_flags)
if(ARDL_NATIVE)
  set(ardl_bench_native_flags -march=native)
endif()
string(REPLACE ";" "," ardl_bench_arms_csv "${ARDL_BENCH_ARMS}")

# ---- the benchmark ------------------------------------------------------------------------------
function(ardl_add_benchmark name)
  cmake_parse_arguments(ARG "PINOCCHIO" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ardl::ardl ardl_kdl_peer benchmark::benchmark)
  if(ARG_PINOCCHIO AND ARDL_BENCH_HAVE_PINOCCHIO)
    target_link_libraries(${name} PRIVATE ardl_pinocchio_peer)  # defines ARDL_BENCH_PINOCCHIO
  endif()
  target_compile_options(${name} PRIVATE -O3 ${ardl_bench_native_flags} -Wall -Wextra -Wno-maybe-uninitialized)
  target_compile_definitions(${name} PRIVATE
    ARDL_BENCH_CHAIN_DIR="${ARDL_BENCH_CHAIN_DIR}"
    ARDL_BENCH_ARMS=${ardl_bench_arms_csv}
    ARDL_BENCH_JUNCTION="${ardl_bench_junction}")
  add_dependencies(${name} ardl_bench_chains)
endfunction()
ardl_add_benchmark(bench_dynamics PINOCCHIO)
ardl_add_benchmark(bench_regressors PINOCCHIO)
ardl_add_benchmark(bench_controllers)
ardl_add_benchmark(bench_learning)
ardl_add_benchmark(bench_gaussian_mixture)
ardl_add_benchmark(bench_semi_parametric)
ardl_add_benchmark(bench_floating_base)
if(TARGET ardl_sim)  # the MJCF models of tests/data/mjcf, compiled by MuJoCo
  target_link_libraries(bench_floating_base PRIVATE ardl::sim)
  target_compile_definitions(bench_floating_base PRIVATE
    ARDL_BENCH_MJCF_DIR="${CMAKE_SOURCE_DIR}/tests/data/mjcf")
endif()

# ARDL against KDL as a test: tests/CMakeLists.txt (kdl_oracle_test).
