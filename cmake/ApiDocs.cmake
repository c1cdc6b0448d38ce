# API reference from the public headers (Doxygen; Debian's doxygen package). The target api_docs
# (not part of ALL) writes it into <build>/docs/api/html. The test api_docs_complete runs the same
# configuration and fails on any Doxygen warning, so every public function, class and member of
# include/ardl stays documented (docs/Doxyfile.in: WARN_AS_ERROR = FAIL_ON_WARNINGS).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(ARDL_API_DOCS_DIR ${CMAKE_BINARY_DIR}/docs/api)
  configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${ARDL_API_DOCS_DIR}/Doxyfile @ONLY)
  add_custom_target(api_docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${ARDL_API_DOCS_DIR}/Doxyfile
    WORKING_DIRECTORY ${ARDL_API_DOCS_DIR}
    COMMENT "Writing the API reference into ${ARDL_API_DOCS_DIR}/html"
    VERBATIM)
  if(ARDL_BUILD_TESTS)
    # Needs no build. With WARN_AS_ERROR = FAIL_ON_WARNINGS doxygen prints its findings as
    # "error:" and exits non-zero; the expression also catches a doxygen that only warns.
    add_test(NAME api_docs_complete COMMAND ${DOXYGEN_EXECUTABLE} ${ARDL_API_DOCS_DIR}/Doxyfile
             WORKING_DIRECTORY ${ARDL_API_DOCS_DIR})
    set_tests_properties(api_docs_complete PROPERTIES FAIL_REGULAR_EXPRESSION "warning:|error:")
  endif()
else()
  message(STATUS "doxygen not found: no api_docs target and no api_docs_complete test "
                 "(Debian package doxygen)")
endif()
