# Thin executables over the library; all land in build/bin/.
# The cubemono command line (cubemono_main) as an object library: the executable adds main, and the
# fuzz harness of the command line (tests/fuzz) links the same objects instead of compiling them again.
# Each command is one file of commands/ (declared once: options, help, the library call); cli/ holds
# the exit contract, the validators and the shared option groups.
add_library(cubemono_cli OBJECT cubemono.cpp commands/exact.cpp commands/verify_branching.cpp commands/tables.cpp
            commands/certificates.cpp commands/lattice.cpp commands/spectrum.cpp commands/studies.cpp commands/figures.cpp)
target_include_directories(cubemono_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The command layer at -O1 (as the tests): it parses options and formats reports, and the work is in
# the libraries, at the build's own level; -O3 on CLI11's and the reports' templates in ten files
# cost a third more of their compile time for nothing measurable at run time.
set(CUBEMONO_TOOL_OPTIMIZATION $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
target_compile_options(cubemono_cli PRIVATE ${CUBEMONO_TOOL_OPTIMIZATION})
target_link_libraries(cubemono_cli PUBLIC CLI11::CLI11 cubemono::certificates cubemono::lattice_checks cubemono::output cubemono::io
                      cubemono::spectrum cubemono::cross_check cubemono::oracle cubemono::corner_states cubemono::butterfly
                      cubemono::lowest_landau_level cubemono::lll_certificates cubemono::folder_write cubemono::version)
# --backend slepc opens the plug-in (src/CMakeLists.txt) from the build tree's lib/cubemono or,
# installed, from the library directory beside the executable's bin/.
target_link_libraries(cubemono_cli PUBLIC ${CMAKE_DL_LIBS})
file(RELATIVE_PATH CUBEMONO_SLEPC_PLUGIN_RELATIVE "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}/cubemono/libcubemono_slepc.so")
target_compile_definitions(cubemono_cli PRIVATE CUBEMONO_SLEPC_PLUGIN_RELATIVE="${CUBEMONO_SLEPC_PLUGIN_RELATIVE}"
                           CUBEMONO_SLEPC_PLUGIN_BUILD="${PROJECT_BINARY_DIR}/lib/cubemono/libcubemono_slepc.so")
if(CUBEMONO_HAVE_SLEPC)
  target_compile_definitions(cubemono_cli PRIVATE CUBEMONO_HAVE_SLEPC=1)
endif()
add_executable(cubemono cubemono_main.cpp)
target_link_libraries(cubemono PRIVATE cubemono_cli)
# The plug-in's references to cubemono (the eigensolver's helpers) resolve against the executable.
set_target_properties(cubemono PROPERTIES ENABLE_EXPORTS ON)
if(CUBEMONO_HAVE_SLEPC)
  add_dependencies(cubemono cubemono_slepc_backend)
endif()
# The figures' plotting script and the interpreter that runs it (Debian's python3 with
# python3-matplotlib, as for the Python module; $CUBEMONO_PYTHON overrides it at run time).
if(EXISTS /usr/bin/python3)
  set(CUBEMONO_PLOT_PYTHON /usr/bin/python3)
else()
  set(CUBEMONO_PLOT_PYTHON python3)
endif()
# The installed script is found relative to the installed executable (bin/../share/cubemono), so
# that an install under any prefix, moved or staged with DESTDIR, finds its own copy.
file(RELATIVE_PATH CUBEMONO_PLOT_SCRIPT_RELATIVE "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/cubemono/plot_figures.py")
target_compile_definitions(cubemono_cli PRIVATE
  CUBEMONO_PLOT_PYTHON="${CUBEMONO_PLOT_PYTHON}"
  CUBEMONO_PLOT_SCRIPT_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/plot_figures.py"
  CUBEMONO_PLOT_SCRIPT_RELATIVE="${CUBEMONO_PLOT_SCRIPT_RELATIVE}")
install(FILES plot_figures.py DESTINATION ${CMAKE_INSTALL_DATADIR}/cubemono)
add_executable(verify-branching verify_branching.cpp commands/verify_branching.cpp)
target_include_directories(verify-branching PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(verify-branching PRIVATE ${CUBEMONO_TOOL_OPTIMIZATION})
target_link_libraries(verify-branching PRIVATE CLI11::CLI11 cubemono::report cubemono::lowest_landau_level cubemono::surface_landau_level cubemono::folder_write cubemono::version)
install(TARGETS cubemono verify-branching RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
