cmake_minimum_required(VERSION 3.22)
project(ardl VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Adaptive Robot Dynamics Learning: rigid-body dynamics, regressors, adaptive control")

option(ARDL_BUILD_TESTS "Build the test suite" ON)
option(ARDL_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark, KDL)" OFF)
option(ARDL_BUILD_APPS "Build the command-line programs" ON)
option(ARDL_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG" CACHE STRING "" FORCE)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/ardl/version.hpp @ONLY)

add_library(ardl SHARED
  src/algorithms/common.cpp
  src/algorithms/coriolis.cpp
  src/algorithms/coriolis_base_frame.cpp
  src/algorithms/dynamics_derivatives.cpp
  src/algorithms/energy.cpp
  src/algorithms/forward_dynamics.cpp
  src/algorithms/forward_dynamics_reference.cpp
  src/algorithms/gravity.cpp
  src/algorithms/inverse_dynamics.cpp
  src/algorithms/inverse_dynamics_reference.cpp
  src/algorithms/rnea_passes.cpp
  src/algorithms/jacobian.cpp
  src/algorithms/kinematics.cpp
  src/algorithms/mass_matrix.cpp
  src/algorithms/mass_matrix_base_frame.cpp
  src/algorithms/multi_dof_dynamics.cpp
  src/algorithms/multi_dof_slotine_li.cpp
  src/algorithms/multi_dof_derivatives.cpp
  src/core/workspace.cpp
  src/control/adaptation_options.cpp
  src/control/adaptive_controller.cpp
  src/control/base_regressor_products.cpp
  src/control/composite_adaptive_controller.cpp
  src/control/computed_torque_controller.cpp
  src/control/controller.cpp
  src/control/direct_adaptive_controller.cpp
  src/control/feedback_controller.cpp
  src/control/gain_design.cpp
  src/control/regressor_correction.cpp
  src/control/semi_parametric_controller.cpp
  src/io/urdf.cpp
  src/learning/incremental_gaussian_mixture.cpp
  src/learning/semi_parametric_gaussian_mixture.cpp
  src/model/check_inputs.cpp
  src/model/inertial_parameters.cpp
  src/model/model.cpp
  src/model/configuration.cpp
  src/model/model_builder.cpp
  src/model/model_diagnostic.cpp
  src/regressors/base_frame_blocks.cpp
  src/regressors/base_parameters.cpp
  src/regressors/filtered_regressor.cpp
  src/regressors/regressor_derivatives.cpp
  src/regressors/parameter_layout.cpp
  src/identification/excitation.cpp
  src/identification/least_squares.cpp
  src/identification/physical_identification.cpp
  src/learning/rbf_network.cpp
  src/learning/semi_parametric_rbf_network.cpp
  src/learning/sobol_sequence.cpp
  src/regressors/regressors.cpp
  src/spatial/pose_exp.cpp
  src/spatial/rotation.cpp
)
add_library(ardl::ardl ALIAS ardl)
target_include_directories(ardl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ardl PUBLIC Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES} PkgConfig::TINYXML2)
target_include_directories(ardl PRIVATE ${urdfdom_INCLUDE_DIRS})
# Eigen's alignment decides object layouts and how Eigen allocates and frees heap memory: with
# AVX, Eigen 3.4 over-allocates and stores the original pointer in front of each block, without
# AVX it calls plain malloc/free, so a matrix allocated on one side and freed on the other
# corrupts the heap. We pin (1) the alignment Eigen may assume for user objects to 16 bytes, so
# layouts and loads agree, and (2) Eigen's own over-allocating allocator on both sides: its free()
# reads the stored pointer and works whichever alignment the allocating side used (plain malloc
# would not do: Eigen's AVX code assumes its internal buffers are 32/64-byte aligned).
# Consumers built with any SIMD flags can then share Eigen objects with the library.
set(ARDL_EIGEN_DEFINITIONS EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16
    EIGEN_MALLOC_ALREADY_ALIGNED=0)
target_compile_definitions(ardl PUBLIC ${ARDL_EIGEN_DEFINITIONS})
# Warnings and the machine flag of the libraries (libardl, libardl_sim).
set(ARDL_LIBRARY_COMPILE_OPTIONS -Wall -Wextra -Wpedantic
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized> $<$<BOOL:${ARDL_NATIVE}>:-march=native>)
target_compile_options(ardl PRIVATE ${ARDL_LIBRARY_COMPILE_OPTIONS})
target_link_options(ardl PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/ardl.map)
set_target_properties(ardl PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ardl.map)
set_target_properties(ardl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# ---- install and package config ---------------------------------------------------------------
install(TARGETS ardl EXPORT ardlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ardl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/ardl/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ardl)
install(FILES models/kuka_lwr4.urdf models/kuka_lwr4.xml models/franka_panda.urdf models/franka_panda.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ardl/models OPTIONAL)
install(EXPORT ardlTargets NAMESPACE ardl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ardl)
configure_package_config_file(cmake/ardlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ardlConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ardl)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ardlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ardlConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ardlConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ardl)
# The .pc file finds its prefix relative to itself, so an installed tree can be moved.
file(RELATIVE_PATH ARDL_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(cmake/ardl.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ardl.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ardl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(ARDL_MODEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/models)

# MuJoCo simulation and tracking experiments (ardl::sim, needs libmujoco).
option(ARDL_BUILD_SIM "Build the MuJoCo simulation library ardl::sim" ON)
if(ARDL_BUILD_SIM)
  add_subdirectory(src/sim)
endif()

# Before every subdirectory that registers tests (apps, examples): add_test() is ignored where
# testing is not yet enabled.
if(ARDL_BUILD_TESTS)
  enable_testing()
endif()
if(ARDL_BUILD_APPS)
  add_subdirectory(apps)
endif()
option(ARDL_BUILD_PYTHON "Build the Python module ardl (pybind11-dev, python3-dev)" ON)
if(ARDL_BUILD_PYTHON)
  if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  add_subdirectory(python)
endif()
if(ARDL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# API reference (target api_docs) and its completeness test, when doxygen is installed.
include(cmake/ApiDocs.cmake)
if(ARDL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

option(ARDL_BUILD_EXAMPLES "Build the examples" ON)
if(ARDL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
