# The Python module `cubemono` (pybind11), built into build/python so that
#   PYTHONPATH=build/python python3 -c 'import cubemono'
# works after the build, and installed with the package into Python's site-packages layout.
# NO_EXTRAS: no link-time optimization (the libraries are not LTO objects, so it gains nothing, and
# GCC's lto-wrapper prints a warning for its serial LTRANS jobs) and no stripping.
pybind11_add_module(cubemono_python MODULE NO_EXTRAS cubemono_module.cpp)
set_target_properties(cubemono_python PROPERTIES OUTPUT_NAME cubemono LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# The modules it binds (not the umbrella target): the quick start builds this and verify-branching alone.
target_link_libraries(cubemono_python PRIVATE cubemono::claims cubemono::oracle cubemono::butterfly cubemono::continuum
                                              cubemono::corner_states cubemono::surface_figure_studies cubemono::branching cubemono::spectrum
                                              cubemono::gauge_rotation cubemono::version cubemono::output)
install(TARGETS cubemono_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
