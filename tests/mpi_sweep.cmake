# The MPI run of a sweep writes the file the serial run writes (ctest: sweep_mpi). Run with
#   cmake -DMPIEXEC=… -DNP_FLAG=-n -DTILLSIM=… -DTILLSIM_MPI=… -DSWEEP=… -DOUT_DIR=… -P mpi_sweep.cmake
file(MAKE_DIRECTORY ${OUT_DIR})
execute_process(COMMAND ${TILLSIM} sweep ${SWEEP} --out ${OUT_DIR}/serial.csv -q RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "serial sweep failed: ${rc}")
endif()
# As root (containers, CI) mpirun needs the two OMPI_ALLOW_RUN_AS_ROOT variables (set by ctest);
# two ranks may be more than the cores: --oversubscribe.
execute_process(COMMAND ${MPIEXEC} ${NP_FLAG} 2 --oversubscribe ${TILLSIM_MPI} sweep ${SWEEP} --out ${OUT_DIR}/mpi.csv
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT_DIR}/serial.csv ${OUT_DIR}/mpi.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the MPI file differs from the serial one")
endif()
message(STATUS "MPI and serial sweeps are byte-identical")
