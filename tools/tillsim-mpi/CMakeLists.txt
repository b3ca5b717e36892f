# tillsim-mpi: sweeps across MPI ranks, built when OpenMPI (Debian's libopenmpi-dev) is found.
add_executable(tillsim-mpi main.cpp)
target_link_libraries(tillsim-mpi PRIVATE tillsim::tillsim MPI::MPI_CXX CLI11::CLI11 fmt::fmt)
