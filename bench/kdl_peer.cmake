# The KDL peer targets, shared by bench/ and tests/ (included once).
if(TARGET ardl_kdl_peer)
  return()
endif()
find_package(orocos_kdl REQUIRED)
set(ARDL_KDL_PEER_DIR ${CMAKE_CURRENT_LIST_DIR})
# ---- the KDL peer (see kdl_peer.hpp) ----------------------------------------------------------
# The KDL side: a module loaded with dlopen(RTLD_LOCAL | RTLD_DEEPBIND). No -march=native and no
# ARDL (so Eigen's default settings, as Debian built liborocos-kdl); hidden visibility and
# -Bsymbolic so its own Eigen instantiations bind to themselves.
add_library(ardl_kdl_peer_module MODULE ${ARDL_KDL_PEER_DIR}/kdl_peer_module.cpp)
target_include_directories(ardl_kdl_peer_module PRIVATE ${ARDL_KDL_PEER_DIR})
target_include_directories(ardl_kdl_peer_module SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ardl_kdl_peer_module PRIVATE ${orocos_kdl_LIBRARIES} Eigen3::Eigen)
target_compile_options(ardl_kdl_peer_module PRIVATE -Wall -Wextra)
target_link_options(ardl_kdl_peer_module PRIVATE -Wl,-Bsymbolic)
# Every symbol resolved at link time, except under Clang's sanitizers: their runtime lives in the
# executable that loads the module.
if(NOT CMAKE_SHARED_LINKER_FLAGS MATCHES "-fsanitize")
  target_link_options(ardl_kdl_peer_module PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(ardl_kdl_peer_module PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(CMAKE_CXX_FLAGS MATCHES "-march" OR CMAKE_CXX_FLAGS_RELEASE MATCHES "-march")
  message(WARNING "CMAKE_CXX_FLAGS carry -march: the KDL peer module will be built with it, and "
                  "code built for another ISA than Debian's KDL may crash. Use ARDL_NATIVE instead.")
endif()
# The ARDL side: a loader with the plain-double KdlPeer class (no Eigen, no KDL). Link this.
add_library(ardl_kdl_peer STATIC ${ARDL_KDL_PEER_DIR}/kdl_peer.cpp)
target_include_directories(ardl_kdl_peer PUBLIC ${ARDL_KDL_PEER_DIR})
target_compile_definitions(ardl_kdl_peer PRIVATE
  ARDL_KDL_PEER_MODULE_PATH="$<TARGET_FILE:ardl_kdl_peer_module>")
target_link_libraries(ardl_kdl_peer PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(ardl_kdl_peer PRIVATE -Wall -Wextra)
add_dependencies(ardl_kdl_peer ardl_kdl_peer_module)

