# A C++ project outside psd's tree that uses the installed psd.
cmake_minimum_required(VERSION 3.20)
project(psd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(psd 0.1 REQUIRED)
add_executable(consumer main.cpp)
# psd::dominance alone: eq. (8) without MPI, MuJoCo, PLplot or Clp (install_test.sh checks the link line)
target_link_libraries(consumer PRIVATE psd::dominance)
