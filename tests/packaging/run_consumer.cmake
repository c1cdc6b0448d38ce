# Installs the ARDL build into a scratch prefix, builds the consumer project against it with
# plain flags (no -march=native), and runs both consumer executables; runs the installed `ardl`
# program and imports the installed Python package, each finding libardl and its data files
# from the prefix alone (no LD_LIBRARY_PATH, no source tree).
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/install)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${ARDL_BUILD_DIR} --prefix ${prefix})
function(expect_output what expected)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${expected}")
    message(FATAL_ERROR "${what}: expected '${expected}', got (${rc}):\n${out}\n${err}")
  endif()
  message("${what}: ${out}")
endfunction()
if(WITH_PROGRAM)
  expect_output("installed ardl --version" "^${VERSION}" ${prefix}/bin/ardl --version)
  # The default model is the installed copy in share/ardl/models.
  expect_output("installed ardl info" "share/ardl/models/kuka_lwr4.urdf" ${prefix}/bin/ardl info)
endif()
if(WITH_PYTHON)
  expect_output("installed Python package" "^${VERSION} 7 "
    ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/lib/python3/dist-packages
    ${PYTHON} -c "import ardl, ardl.plot\nm = ardl.load_urdf('${MODEL_FILE}')\nprint(ardl.__version__, m.nv, ardl.__file__)")
endif()
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig:${prefix}/lib/x86_64-linux-gnu/pkgconfig)
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_FLAGS=-O2 -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
set(ENV{LD_LIBRARY_PATH} ${prefix}/lib:${prefix}/lib/x86_64-linux-gnu)
run(${WORK_DIR}/build/consumer_cmake ${MODEL_FILE})
run(${WORK_DIR}/build/consumer_pkgconfig ${MODEL_FILE})
