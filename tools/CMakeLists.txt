add_subdirectory(tillsim)
if(MPI_CXX_FOUND)
  add_subdirectory(tillsim-mpi)
endif()
