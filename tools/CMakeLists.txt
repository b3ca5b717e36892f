add_subdirectory(tillsim)
