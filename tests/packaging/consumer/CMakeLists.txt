# A user's project: finds the installed ARDL with find_package and with pkg-config.
cmake_minimum_required(VERSION 3.22)
project(ardl_consumer LANGUAGES CXX)
find_package(ardl 0.1 REQUIRED)
add_executable(consumer_cmake main.cpp)
target_link_libraries(consumer_cmake PRIVATE ardl::ardl)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ARDL_PC REQUIRED IMPORTED_TARGET ardl)
add_executable(consumer_pkgconfig main.cpp)
target_link_libraries(consumer_pkgconfig PRIVATE PkgConfig::ARDL_PC)
