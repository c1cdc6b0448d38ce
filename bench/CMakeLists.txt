# Benchmarks (ARDL_BUILD_BENCHMARKS=ON): ARDL against KDL on chains of KUKA LWR IV arms.
#
#   ardl_kdl_peer    static library: KDL behind a plain-double interface (kdl_peer.hpp). Compiled
#                    WITHOUT -march=native: Debian's KDL is built for baseline x86-64 and its
#                    objects must not be touched by AVX-512 code (see kdl_peer.hpp).
#   bench_dynamics   Google Benchmark binary (-O3, and -march=native when ARDL_NATIVE is ON).
#   kdl_oracle_test  GoogleTest: ARDL against KDL to 1e-10 relative (built when GTest is found).
#   ardl_bench_chains  generates the chains into <build>/bench/models at build time.

find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(GTest QUIET)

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

# ---- the KDL peer: no -march=native, no ARDL (so no ARDL Eigen definitions) -------------------
add_library(ardl_kdl_peer STATIC kdl_peer.cpp)
target_include_directories(ardl_kdl_peer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ardl_kdl_peer SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ardl_kdl_peer PRIVATE ${orocos_kdl_LIBRARIES} Eigen3::Eigen)
target_compile_options(ardl_kdl_peer PRIVATE -Wall -Wextra)
if(CMAKE_CXX_FLAGS MATCHES "-march" OR CMAKE_CXX_FLAGS_RELEASE MATCHES "-march")
  message(WARNING "CMAKE_CXX_FLAGS carry -march: ardl_kdl_peer will be built with it, and code "
                  "built for another ISA than Debian's KDL may crash. Use ARDL_NATIVE instead.")
endif()

set(ardl_bench_native_flags)
if(ARDL_NATIVE)
  set(ardl_bench_native_flags -march=native)
endif()
string(REPLACE ";" "," ardl_bench_arms_csv "${ARDL_BENCH_ARMS}")

# WORKAROUND for a library bug, see eigen_cross_instantiations.cpp: libardl.so references Eigen's
# Vector3d::cross() instantiations that it does not define. Remove with the fix in spatial.hpp.
add_library(ardl_bench_eigen_cross OBJECT eigen_cross_instantiations.cpp)
target_link_libraries(ardl_bench_eigen_cross PRIVATE ardl::ardl)
target_compile_options(ardl_bench_eigen_cross PRIVATE -O3 ${ardl_bench_native_flags})

# ---- the benchmark ------------------------------------------------------------------------------
add_executable(bench_dynamics bench_dynamics.cpp $<TARGET_OBJECTS:ardl_bench_eigen_cross>)
target_link_libraries(bench_dynamics PRIVATE ardl::ardl ardl_kdl_peer benchmark::benchmark)
target_compile_options(bench_dynamics PRIVATE -O3 ${ardl_bench_native_flags} -Wall -Wextra -Wno-maybe-uninitialized)
target_compile_definitions(bench_dynamics PRIVATE
  ARDL_BENCH_CHAIN_DIR="${ARDL_BENCH_CHAIN_DIR}"
  ARDL_BENCH_ARMS=${ardl_bench_arms_csv}
  ARDL_BENCH_JUNCTION="${ardl_bench_junction}")
add_dependencies(bench_dynamics ardl_bench_chains)

# ---- ARDL against KDL as a test (the lead may move this into tests/) ---------------------------
if(GTest_FOUND)
  add_executable(kdl_oracle_test kdl_oracle_test.cpp $<TARGET_OBJECTS:ardl_bench_eigen_cross>)
  target_link_libraries(kdl_oracle_test PRIVATE ardl::ardl ardl_kdl_peer GTest::gtest_main)
  # Same flags as the library on purpose: the test exercises the native/baseline boundary.
  target_compile_options(kdl_oracle_test PRIVATE ${ardl_bench_native_flags} -Wall -Wextra -Wno-maybe-uninitialized)
  target_compile_definitions(kdl_oracle_test PRIVATE
    ARDL_MODEL_DIR="${ARDL_MODEL_DIR}"
    ARDL_KDL_ORACLE_CHAIN_URDF="${ARDL_BENCH_CHAIN_DIR}/kuka_lwr4_chain3.urdf")
  add_dependencies(kdl_oracle_test ardl_bench_chains)
  add_test(NAME kdl_oracle_test COMMAND kdl_oracle_test)
endif()
