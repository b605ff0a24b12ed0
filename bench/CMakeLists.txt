add_executable(psd_bench core_bench.cpp psd_iteration_bench.cpp sac_bench.cpp io_bench.cpp)
target_link_libraries(psd_bench PRIVATE psd_algo psd_io benchmark::benchmark psd_warnings)
set_target_properties(psd_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
