add_executable(ardl-info ardl_info.cpp)
target_link_libraries(ardl-info PRIVATE ardl::ardl)
target_compile_definitions(ardl-info PRIVATE ARDL_DEFAULT_MODEL="${ARDL_MODEL_DIR}/kuka_lwr4.urdf")
install(TARGETS ardl-info RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
