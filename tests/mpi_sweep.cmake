# The MPI run of a sweep writes the files the serial run writes, CSV, meta.json and checksums
# (ctest: sweep_mpi), whole, as a shard, and resumed; with the flags of `tillsim sweep`. Run with
#   cmake -DMPIEXEC=… -DNP_FLAG=-n -DTILLSIM=… -DTILLSIM_MPI=… -DSWEEP=… -DOUT_DIR=… -P mpi_sweep.cmake
file(REMOVE_RECURSE ${OUT_DIR})
file(MAKE_DIRECTORY ${OUT_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}")
  endif()
endfunction()

function(same a b)
  foreach(ext "" ".meta.json" ".sums")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a}${ext} ${b}${ext} RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${a}${ext} differs from ${b}${ext}")
    endif()
  endforeach()
endfunction()

# As root (containers, CI) mpirun needs the two OMPI_ALLOW_RUN_AS_ROOT variables (set by ctest);
# more ranks than cores need --oversubscribe.
set(mpi ${MPIEXEC} --oversubscribe ${NP_FLAG})

run(${TILLSIM} sweep ${SWEEP} --out ${OUT_DIR}/serial.csv -q)
run(${mpi} 2 ${TILLSIM_MPI} sweep ${SWEEP} --out ${OUT_DIR}/mpi.csv -q)
same(${OUT_DIR}/serial.csv ${OUT_DIR}/mpi.csv)

# Shard 1/3 on 3 ranks: each rank takes every third row of the shard.
run(${TILLSIM} sweep ${SWEEP} --shard 1/3 --out ${OUT_DIR}/serial.csv --quiet)
run(${mpi} 3 ${TILLSIM_MPI} sweep ${SWEEP} --shard 1/3 --out ${OUT_DIR}/mpi.csv --quiet)
same(${OUT_DIR}/serial.part-1-of-3.csv ${OUT_DIR}/mpi.part-1-of-3.csv)

# Resumed from a partial file of 10 rows (header and rows 0-9, with their checksums).
file(READ ${OUT_DIR}/serial.csv csv)
file(READ ${OUT_DIR}/serial.csv.sums sums)
set(rest "${csv}")
set(kept "")
foreach(i RANGE 10)
  string(FIND "${rest}" "\n" nl)
  math(EXPR len "${nl} + 1")
  string(SUBSTRING "${rest}" 0 ${len} line)
  string(APPEND kept "${line}")
  string(SUBSTRING "${rest}" ${len} -1 rest)
endforeach()
string(SUBSTRING "${sums}" 0 187 kept_sums)  # 11 lines of 17 bytes
file(WRITE ${OUT_DIR}/resumed.csv.partial "${kept}")
file(WRITE ${OUT_DIR}/resumed.csv.partial.sums "${kept_sums}")
file(COPY_FILE ${OUT_DIR}/serial.csv.meta.json ${OUT_DIR}/resumed.csv.partial.meta.json)
run(${mpi} 2 ${TILLSIM_MPI} sweep ${SWEEP} --out ${OUT_DIR}/resumed.csv --resume -q)
same(${OUT_DIR}/serial.csv ${OUT_DIR}/resumed.csv)
message(STATUS "MPI and serial sweeps are byte-identical: whole, shard 1/3, resumed")
