# System packages only (installed by scripts/deps.sh); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_package(Threads REQUIRED)
if(PSD_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PSD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
find_package(mujoco QUIET)
# The Python module (PSD_BUILD_PYTHON): Python with its headers and numpy, and
# pybind11. Found here, at the top, so that tests/ sees the same interpreter.
if(PSD_BUILD_PYTHON)
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(NOT Python3_Development.Module_FOUND OR NOT Python3_NumPy_FOUND)
    message(FATAL_ERROR "psd: the Python module needs Python 3 with its headers and numpy "
                        "(Debian: python3-dev python3-numpy; scripts/deps.sh installs them). "
                        "Interpreter: '${Python3_EXECUTABLE}'. Choose one with -DPython3_EXECUTABLE=/usr/bin/python3, "
                        "or build without the module: -DPSD_BUILD_PYTHON=OFF.")
  endif()
  find_package(pybind11 2.6 CONFIG)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "psd: the Python module needs pybind11 (Debian: pybind11-dev; scripts/deps.sh installs it), "
                        "or build without it: -DPSD_BUILD_PYTHON=OFF.")
  endif()
  set(PSD_PYTHON_PATH ${PROJECT_BINARY_DIR}/python)
endif()
