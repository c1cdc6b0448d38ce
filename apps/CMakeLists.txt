# Command-line programs. `ardl` (demo, info) needs the simulation library for its demo.
if(TARGET ardl_sim)
  add_subdirectory(ardl)
else()
  message(STATUS "ardl command not built: it needs ARDL_BUILD_SIM (MuJoCo)")
endif()
