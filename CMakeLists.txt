cmake_minimum_required(VERSION 3.20)
project(psd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PSD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PSD_BUILD_BENCH "Build the Google Benchmark binary" ON)
option(PSD_WERROR "Treat warnings as errors" OFF)
# The Python module (pybind11): scripts/deps.sh installs what it needs, so a
# missing Python or pybind11 is a configure error unless this is OFF.
option(PSD_BUILD_PYTHON "Build the psd Python module" ON)
# Sanitizers for a separate build folder (make sanitize, make fuzz): every
# target is compiled and linked with -fsanitize=<list>, e.g. address,undefined.
set(PSD_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for all targets (empty: none)")
# The libFuzzer target (needs clang; make fuzz configures it).
option(PSD_FUZZ "Build the libFuzzer target (clang)" OFF)
# psd is built on the machine that runs it; the transport pricing loop is
# about 1.4x faster with the host's vector instructions.
# OpenMPI (scripts/deps.sh installs it): sweeps and data-parallel Algorithm 1
# across ranks (docs/scaling.md). Used when found; OFF builds without it.
option(PSD_WITH_MPI "Use MPI when it is found" ON)
option(PSD_NATIVE "Compile for the host CPU (-march=native)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
if(PSD_SANITIZE)
  add_compile_options(-fsanitize=${PSD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PSD_SANITIZE})
endif()
if(PSD_FUZZ)
  # coverage instrumentation for the library the fuzzer drives
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
include(warnings)
include(dependencies)

if(PSD_BUILD_PYTHON)
  # the static libraries end up in the extension module
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(src)
add_subdirectory(apps/psd)
if(PSD_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(install)

if(PSD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PSD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PSD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
