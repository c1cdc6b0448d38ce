# The Pinocchio peer module, a CMake project of its own: ../pinocchio_peer.cmake builds it with
# ExternalProject_Add, configured with CMAKE_CXX_COMPILER=clang++ while ARDL itself is built with
# GCC (one CMake project has one C++ compiler). It can also be configured by hand:
#   CXX=clang++ cmake -S bench/pinocchio_peer -B /tmp/pin-peer -DCMAKE_BUILD_TYPE=Release \
#     -DCMAKE_PREFIX_PATH=/opt/peers/pinocchio
#
#   ardl_pinocchio_peer_module  MODULE: Pinocchio's algorithms (header-only templates) compiled
#                               here with -O3 -march=native and Eigen's default settings, behind
#                               the C interface of ../pinocchio_peer_module_api.h; links only
#                               libpinocchio_parsers.so (the URDF parser) of the installation,
#                               which must be built with the same -march (see ../README.md).
cmake_minimum_required(VERSION 3.22)
project(ardl_pinocchio_peer LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "The Pinocchio peer is meant to be built by Clang; this is "
                  "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}.")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(pinocchio CONFIG REQUIRED)
message(STATUS "Pinocchio peer: pinocchio ${pinocchio_VERSION} from ${pinocchio_DIR}, "
               "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

set(ardl_pinocchio_flags -O3 -march=native)
string(REPLACE ";" " " ardl_pinocchio_flags_text "${ardl_pinocchio_flags}")

add_library(ardl_pinocchio_peer_module MODULE pinocchio_peer_module.cpp)
target_include_directories(ardl_pinocchio_peer_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# pinocchio_parsers brings the headers, Eigen, Boost and urdfdom. With an installation built
# with ENABLE_TEMPLATE_INSTANTIATION=OFF (../README.md) pinocchio_default is header-only, so
# rnea, crba, aba, ... are instantiated in this module, with the flags below.
target_link_libraries(ardl_pinocchio_peer_module PRIVATE pinocchio::pinocchio_parsers)
target_compile_options(ardl_pinocchio_peer_module PRIVATE ${ardl_pinocchio_flags} -Wall -Wextra)
target_compile_definitions(ardl_pinocchio_peer_module PRIVATE
  ARDL_PINOCCHIO_PEER_FLAGS="${ardl_pinocchio_flags_text}")
# Hidden visibility and -Bsymbolic: the module's Eigen and Pinocchio instantiations bind to
# themselves; only the C interface is exported. Every symbol resolved at link time.
set_target_properties(ardl_pinocchio_peer_module PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(ardl_pinocchio_peer_module PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined)
