# ardl::sim: MuJoCo simulation of ARDL models and the tracking experiment. A library of its own,
# so that users of the core need no MuJoCo.
# Debian's mujoco CMake target names a non-existent include folder (libqhull_r): use the library
# and header directly.
find_library(ARDL_MUJOCO_LIBRARY NAMES mujoco REQUIRED)
find_path(ARDL_MUJOCO_INCLUDE mujoco/mujoco.h REQUIRED)

add_library(ardl_sim SHARED
  csv_writer.cpp
  experiment.cpp
  fourier_trajectory.cpp
  mjcf_loader.cpp
  mujoco_parity.cpp
  mujoco_capture.cpp
  phase_statistics.cpp
  simulation.cpp
  summary_json.cpp
)
add_library(ardl::sim ALIAS ardl_sim)
set_target_properties(ardl_sim PROPERTIES EXPORT_NAME sim
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# The public headers do not include MuJoCo's: its include folder and library stay private.
target_link_libraries(ardl_sim PUBLIC ardl::ardl PRIVATE ${ARDL_MUJOCO_LIBRARY})
target_include_directories(ardl_sim PRIVATE ${ARDL_MUJOCO_INCLUDE})
target_compile_options(ardl_sim PRIVATE ${ARDL_LIBRARY_COMPILE_OPTIONS})
# Export only ARDL's symbols, as libardl does (see ardl_sim.map).
target_link_options(ardl_sim PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/ardl_sim.map)
set_target_properties(ardl_sim PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ardl_sim.map)

install(TARGETS ardl_sim EXPORT ardlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
