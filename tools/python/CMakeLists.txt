# The Python module `tillsim` (build/python/tillsim.cpython-*.so, with its type stubs beside it), for
# PYTHONPATH=build/python, and installed where Debian's python3 finds modules of packages.
pybind11_add_module(tillsim_python module.cpp to_document.cpp)
target_link_libraries(tillsim_python PRIVATE tillsim::tillsim fmt::fmt)
set_target_properties(tillsim_python PROPERTIES OUTPUT_NAME tillsim LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
configure_file(tillsim.pyi ${PROJECT_BINARY_DIR}/python/tillsim.pyi COPYONLY)
set(TILLSIM_PYTHON_DIR lib/python3/dist-packages CACHE STRING "Where the Python module is installed, under the prefix")
install(TARGETS tillsim_python LIBRARY DESTINATION ${TILLSIM_PYTHON_DIR} COMPONENT runtime)
install(FILES tillsim.pyi DESTINATION ${TILLSIM_PYTHON_DIR} COMPONENT runtime)
