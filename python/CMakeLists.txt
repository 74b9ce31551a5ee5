# The Python module multihull_nwt (docs/python.md): the native part _core
# (pybind11, linking nwt_cli and the libraries under it) and the pure-Python
# package python/multihull_nwt/, laid out together in build/python/multihull_nwt/
# (PYTHONPATH=build/python) and installed into the prefix's site-packages
# (NWT_PYTHON_INSTALL_DIR, relative to CMAKE_INSTALL_PREFIX).

set(NWT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/multihull_nwt)

pybind11_add_module(multihull_nwt_core MODULE NO_EXTRAS src/module.cpp src/scenario_binding.cpp src/run_binding.cpp
                    src/simulation_binding.cpp src/cli_binding.cpp)
target_link_libraries(multihull_nwt_core PRIVATE nwt_cli)
target_compile_options(multihull_nwt_core PRIVATE -Wall -Wextra)
set_target_properties(multihull_nwt_core PROPERTIES OUTPUT_NAME _core CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${NWT_PYTHON_PACKAGE_DIR})

# The pure-Python files, copied next to _core whenever they change.
file(GLOB NWT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/multihull_nwt/*.py)
set(NWT_PYTHON_COPIES "")
foreach(src ${NWT_PYTHON_SOURCES})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${NWT_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${NWT_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${src} COMMENT "multihull_nwt/${name}")
  list(APPEND NWT_PYTHON_COPIES ${NWT_PYTHON_PACKAGE_DIR}/${name})
endforeach()
configure_file(multihull_nwt/_version.py.in ${NWT_PYTHON_PACKAGE_DIR}/_version.py @ONLY)
add_custom_target(multihull_nwt_python ALL DEPENDS ${NWT_PYTHON_COPIES})
add_dependencies(multihull_nwt_core multihull_nwt_python)

# site-packages relative to the prefix: Debian's interpreter (scheme posix_local)
# searches PREFIX/lib/python3.X/dist-packages for PREFIX = /usr/local; others
# PREFIX/lib/python3.X/site-packages (posix_prefix).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sysconfig as s; d = s.get_default_scheme(); d = d if d in ('posix_local', 'posix_prefix') else 'posix_prefix'; p = os.path.relpath(s.get_path('platlib', d, vars={'platbase': '/P', 'base': '/P'}), '/P'); print(p[len('local/'):] if p.startswith('local/') else p)"
  OUTPUT_VARIABLE NWT_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(NWT_PYTHON_INSTALL_DIR "${NWT_PYTHON_SITE}" CACHE STRING
    "where cmake --install puts the Python package multihull_nwt, relative to the prefix")
install(TARGETS multihull_nwt_core LIBRARY DESTINATION ${NWT_PYTHON_INSTALL_DIR}/multihull_nwt)
install(FILES ${NWT_PYTHON_SOURCES} ${NWT_PYTHON_PACKAGE_DIR}/_version.py
        DESTINATION ${NWT_PYTHON_INSTALL_DIR}/multihull_nwt)
