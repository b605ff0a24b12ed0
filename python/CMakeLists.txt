# The `psd` Python module: pybind11 bindings of the C++ library (the package
# psd with its extension psd._psd), laid out in the build tree as
# build/python/psd/ so that PYTHONPATH=build/python imports it, and installed
# into the interpreter's site directory by `cmake --install`.
set(PSD_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/psd)
pybind11_add_module(psd_python MODULE
  src/module.cpp
  src/convert.cpp
  src/bind_sample_set.cpp
  src/bind_transport.cpp
  src/bind_dominance.cpp
  src/bind_learning.cpp
  src/bind_policy.cpp
  src/bind_stats.cpp)
target_link_libraries(psd_python PRIVATE psd_io psd_algo psd_experiments psd_environments psd_stats psd_warnings)
if(TARGET psd_mujoco)
  target_link_libraries(psd_python PRIVATE psd_mujoco)
  target_compile_definitions(psd_python PRIVATE PSD_WITH_MUJOCO)
endif()
set_target_properties(psd_python PROPERTIES OUTPUT_NAME _psd LIBRARY_OUTPUT_DIRECTORY ${PSD_PYTHON_PACKAGE_DIR})
foreach(py_file __init__.py config.py demonstrations.py envs.py evaluation.py policy.py stats.py torch.py transport.py _psd.pyi py.typed)
  configure_file(psd/${py_file} ${PSD_PYTHON_PACKAGE_DIR}/${py_file} COPYONLY)
endforeach()

# Install: the package into the site directory of the interpreter, relative to
# CMAKE_INSTALL_PREFIX (Debian: lib/python3.X/dist-packages, which with the
# default prefix /usr/local is on /usr/bin/python3's sys.path).
if(NOT DEFINED PSD_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; s = sysconfig.get_default_scheme(); p = sysconfig.get_path('platlib', s, vars={'base': '@', 'platbase': '@'}); p = p[2:]; print(p[6:] if p.startswith('local/') else p, end='')"
    OUTPUT_VARIABLE psd_python_site RESULT_VARIABLE psd_python_site_rc)
  if(NOT psd_python_site_rc EQUAL 0 OR psd_python_site STREQUAL "")
    message(FATAL_ERROR "psd: could not ask ${Python3_EXECUTABLE} for its site directory")
  endif()
  set(PSD_PYTHON_INSTALL_DIR ${psd_python_site} CACHE STRING "Install directory of the psd Python package, relative to the prefix")
endif()
install(TARGETS psd_python LIBRARY DESTINATION ${PSD_PYTHON_INSTALL_DIR}/psd)
install(FILES psd/__init__.py psd/config.py psd/stats.py psd/demonstrations.py psd/envs.py psd/evaluation.py psd/policy.py psd/torch.py psd/transport.py psd/_psd.pyi psd/py.typed DESTINATION ${PSD_PYTHON_INSTALL_DIR}/psd)
