# libFuzzer (clang) targets, one per reader of a file a user gives psd.
# Configure a separate build with clang and -DPSD_FUZZ=ON (`make fuzz` does);
# the whole library is then compiled with ASan + UBSan and fuzzer coverage.
# scripts/fuzz.sh builds the seed corpora and runs every target.
function(psd_fuzzer name)
  add_executable(psd_${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(psd_${name}_fuzzer PRIVATE ${ARGN} psd_warnings)
  target_include_directories(psd_${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(psd_${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(psd_${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endfunction()
psd_fuzzer(evaluate psd_io)                  # sample-set CSVs and the evaluate pipeline
psd_fuzzer(weights psd_io)                   # reward-weight CSVs
psd_fuzzer(model psd_algo)             # policy, SAC actor, network and mixture JSON
psd_fuzzer(checkpoint psd_algo)        # PSD, GAIL and SAC checkpoints
psd_fuzzer(demonstrations psd_experiments)   # <stem>.csv + <stem>_steps.csv
# the seeds only psd can make (checkpoints, models); a plain program
add_executable(psd_fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(psd_fuzz_seeds PRIVATE psd_algo psd_warnings)
target_include_directories(psd_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_custom_target(psd_fuzzers DEPENDS psd_evaluate_fuzzer psd_weights_fuzzer psd_model_fuzzer psd_checkpoint_fuzzer
                                      psd_demonstrations_fuzzer psd_fuzz_seeds)
