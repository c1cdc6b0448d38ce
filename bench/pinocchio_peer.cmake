# The optional Pinocchio peer of the benchmarks (see pinocchio_peer.hpp).
#
# Pinocchio is never a dependency of the project: it is looked for with
# find_package(pinocchio CONFIG QUIET), i.e. through CMAKE_PREFIX_PATH (or pinocchio_DIR), and
# when it is absent, or no Clang is found, the benchmarks are built without their Pinocchio rows.
# How to build the Pinocchio installation this expects: README.md, "The Pinocchio peer".
#
# Design. The peer must be compiled by Clang with -O3 -march=native while the project is built by
# GCC, and one CMake project has one C++ compiler. So the Pinocchio code is a CMake project of its
# own, pinocchio_peer/, which ExternalProject_Add configures with CMAKE_CXX_COMPILER set to
# Clang and builds at build time (BUILD_ALWAYS: its own make decides what is out of date). It
# produces one module, libardl_pinocchio_peer_module.so, behind a C interface
# (pinocchio_peer_module_api.h). The project side is ardl_pinocchio_peer, a static library
# built by GCC with the plain-double PinocchioPeer class, which loads the module with dlopen as
# the KDL peer does: nothing compiled by one compiler links against C++ objects of the other,
# and Pinocchio's Eigen settings never meet libardl.so's.
#
# Sets ARDL_BENCH_HAVE_PINOCCHIO (ON when the peer is built) for CMakeLists.txt.
set(ARDL_BENCH_HAVE_PINOCCHIO OFF)
set(ARDL_BENCH_PINOCCHIO ON CACHE BOOL
    "Build the Pinocchio peer when find_package(pinocchio CONFIG) finds Pinocchio")
if(NOT ARDL_BENCH_PINOCCHIO)
  message(STATUS "Pinocchio peer: disabled (ARDL_BENCH_PINOCCHIO=OFF)")
  return()
endif()

# Inside a function: the package's configuration (and those of its dependencies) set variables
# that should not leak into the project; only the results are passed up.
function(ardl_bench_find_pinocchio)
  find_package(pinocchio CONFIG QUIET)
  set(ardl_pinocchio_found ${pinocchio_FOUND} PARENT_SCOPE)
  set(ardl_pinocchio_version "${pinocchio_VERSION}" PARENT_SCOPE)
endfunction()
ardl_bench_find_pinocchio()
if(NOT ardl_pinocchio_found)
  message(STATUS "Pinocchio peer: pinocchio not found (CMAKE_PREFIX_PATH or pinocchio_DIR), "
                 "the benchmarks are built without it")
  return()
endif()
find_program(ARDL_BENCH_PINOCCHIO_CXX NAMES clang++ clang++-19 clang++-18 clang++-17 clang++-16
             clang++-15 clang++-14 DOC "Clang C++ compiler for the Pinocchio peer module")
if(NOT ARDL_BENCH_PINOCCHIO_CXX)
  message(STATUS "Pinocchio peer: pinocchio ${ardl_pinocchio_version} found at ${pinocchio_DIR} "
                 "but no clang++ (ARDL_BENCH_PINOCCHIO_CXX), the benchmarks are built without it")
  return()
endif()
message(STATUS "Pinocchio peer: pinocchio ${ardl_pinocchio_version} at ${pinocchio_DIR}, "
               "module built by ${ARDL_BENCH_PINOCCHIO_CXX} with -O3 -march=native")
if(NOT ardl_pinocchio_version VERSION_EQUAL 3.7.0)
  message(STATUS "Pinocchio peer: the figures in bench/README.md are for Pinocchio 3.7.0")
endif()

include(ExternalProject)
set(ardl_pinocchio_peer_dir ${CMAKE_CURRENT_BINARY_DIR}/pinocchio_peer)
set(ARDL_PINOCCHIO_PEER_MODULE ${ardl_pinocchio_peer_dir}/${CMAKE_SHARED_MODULE_PREFIX})
string(APPEND ARDL_PINOCCHIO_PEER_MODULE ardl_pinocchio_peer_module${CMAKE_SHARED_MODULE_SUFFIX})
ExternalProject_Add(ardl_pinocchio_peer_module
  SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/pinocchio_peer
  BINARY_DIR ${ardl_pinocchio_peer_dir}
  # Cache arguments keep list values (CMAKE_PREFIX_PATH) intact.
  CMAKE_CACHE_ARGS
    -DCMAKE_CXX_COMPILER:FILEPATH=${ARDL_BENCH_PINOCCHIO_CXX}
    -DCMAKE_BUILD_TYPE:STRING=Release
    -Dpinocchio_DIR:PATH=${pinocchio_DIR}
    -DCMAKE_PREFIX_PATH:STRING=${CMAKE_PREFIX_PATH}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  BUILD_BYPRODUCTS ${ARDL_PINOCCHIO_PEER_MODULE})

# The project side: a loader with the plain-double PinocchioPeer class (no Eigen, no Pinocchio).
add_library(ardl_pinocchio_peer STATIC ${CMAKE_CURRENT_LIST_DIR}/pinocchio_peer.cpp)
target_include_directories(ardl_pinocchio_peer PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_compile_definitions(ardl_pinocchio_peer
  PRIVATE ARDL_PINOCCHIO_PEER_MODULE_PATH="${ARDL_PINOCCHIO_PEER_MODULE}"
  PUBLIC ARDL_BENCH_PINOCCHIO=1)
target_link_libraries(ardl_pinocchio_peer PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(ardl_pinocchio_peer PRIVATE -Wall -Wextra)
add_dependencies(ardl_pinocchio_peer ardl_pinocchio_peer_module)
set(ARDL_BENCH_HAVE_PINOCCHIO ON)
