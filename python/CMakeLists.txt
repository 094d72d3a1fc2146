# The Python module `cubemono` (pybind11), built into build/python so that
#   PYTHONPATH=build/python python3 -c 'import cubemono'
# works after the build, and installed with the package into Python's site-packages layout.
pybind11_add_module(cubemono_python MODULE cubemono_module.cpp)
set_target_properties(cubemono_python PROPERTIES OUTPUT_NAME cubemono LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(cubemono_python PRIVATE cubemono::cubemono)
install(TARGETS cubemono_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
