# libFuzzer (clang) over the CSV reader and the evaluate pipeline. Configure a
# separate build with clang and -DPSD_FUZZ=ON (`make fuzz` does); the whole
# library is then compiled with ASan + UBSan and fuzzer coverage.
add_executable(psd_evaluate_fuzzer evaluate_fuzzer.cpp)
target_link_libraries(psd_evaluate_fuzzer PRIVATE psd_core psd_io psd_warnings)
target_compile_options(psd_evaluate_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(psd_evaluate_fuzzer PRIVATE -fsanitize=fuzzer)
