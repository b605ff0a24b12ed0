include(GoogleTest)

function(psd_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE psd_io psd_clp psd_distributed GTest::gtest GTest::gtest_main psd_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

psd_test(core_test core/sample_set_test.cpp core/interrupt_test.cpp core/rng_test.cpp core/file_test.cpp core/sha256_test.cpp core/parallel_test.cpp
         core/distributed_test.cpp)
psd_test(ot_test ot/exact_test.cpp ot/regularized_test.cpp ot/sorted_1d_test.cpp)
psd_test(dominance_test dominance/subdominance_test.cpp dominance/pareto_test.cpp dominance/stochastic_test.cpp
         dominance/risk_test.cpp dominance/pss_test.cpp dominance/bound_test.cpp dominance/properties_test.cpp
         dominance/certificate_test.cpp)
psd_test(io_test io/csv_test.cpp io/plan_test.cpp)
psd_test(stats_test stats/stats_test.cpp)
target_link_libraries(stats_test PRIVATE psd_stats)
psd_test(plot_test plot/figure_test.cpp)
target_link_libraries(plot_test PRIVATE psd_plot)

# CLI tests run the built binary on examples/ and on malformed files.
if(TARGET psd_reacher)
  set(PSD_CLI_WITH_REACHER 1)
else()
  set(PSD_CLI_WITH_REACHER 0)
endif()
add_test(NAME cli_test COMMAND ${CMAKE_COMMAND} -E env PSD=$<TARGET_FILE:psd> EXAMPLES=${PROJECT_SOURCE_DIR}/examples
         WITH_REACHER=${PSD_CLI_WITH_REACHER} bash ${PROJECT_SOURCE_DIR}/tests/cli/cli_test.sh)

function(psd_experiments_test name)
  psd_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE psd_experiments)
  target_compile_definitions(${name} PRIVATE PSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
psd_experiments_test(env_test env/grid_world_test.cpp)
psd_experiments_test(algo_test algo/grid_baselines_test.cpp algo/fully_realizable_psd_test.cpp)
psd_experiments_test(experiments_test experiments/lava_world_test.cpp)

psd_test(policy_test algo/gaussian_mlp_test.cpp algo/mlp_test.cpp algo/ppo_test.cpp algo/gail_test.cpp algo/sac_test.cpp
         algo/batched_rollout_test.cpp
         env/point_bot_test.cpp)
target_link_libraries(policy_test PRIVATE psd_algo)
target_sources(policy_test PRIVATE algo/psd_policy_gradient_test.cpp)
psd_experiments_test(pointbot_experiment_test experiments/pointbot_test.cpp experiments/readings_test.cpp
                     experiments/registry_test.cpp experiments/learners_test.cpp experiments/aggregate_test.cpp
                     experiments/policy_tables_test.cpp)
target_link_libraries(pointbot_experiment_test PRIVATE psd_environments)
if(TARGET psd_mujoco)
  psd_test(mujoco_test env/reacher_test.cpp)
  target_link_libraries(mujoco_test PRIVATE psd_mujoco)
endif()
if(TARGET psd_reacher)
  psd_experiments_test(reacher_test experiments/reacher_test.cpp)
  target_link_libraries(reacher_test PRIVATE psd_reacher)
  # the SAC experts of psd generate reacher, stopped by SIGTERM and resumed
  add_test(NAME sac_resume_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/sac_resume_test.sh $<TARGET_FILE:psd>)
endif()

# The installed tree: headers, libraries, psdConfig.cmake and the CLI, used by
# a project outside this tree.
# With the Python module, also that the installed package imports from the
# prefix's site directory.
if(PSD_BUILD_PYTHON)
  set(psd_install_python ${Python3_EXECUTABLE} ${PSD_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/install_test.sh ${PROJECT_BINARY_DIR}
         ${psd_install_python})

# The Python module: pytest on tests/python with the build tree's package,
# the CLI (for bit-identity checks) and Debian's numpy, POT and PyTorch.
if(PSD_BUILD_PYTHON)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE psd_pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(psd_pytest_missing)
    message(FATAL_ERROR "psd: the Python tests need pytest for ${Python3_EXECUTABLE} (Debian: python3-pytest; "
                        "scripts/deps.sh installs it)")
  endif()
  add_test(NAME python_test
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PSD_PYTHON_PATH} PSD_CLI=$<TARGET_FILE:psd>
                   PSD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  # pip install --no-build-isolation . into a fresh venv (pyproject.toml, setup.py), then train from it
  add_test(NAME python_package_test
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/python_package/pip_install_test.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE})
  # the examples type-check against the module's stubs (python/psd/_psd.pyi)
  add_test(NAME python_types_test
           COMMAND ${CMAKE_COMMAND} -E env MYPYPATH=${PSD_PYTHON_PATH}
                   ${Python3_EXECUTABLE} -m mypy --strict --cache-dir ${PROJECT_BINARY_DIR}/mypy_cache
                   ${PROJECT_SOURCE_DIR}/examples/python)
endif()

# MPI: mpirun -np 2 against one process; docs/scaling.md.
if(PSD_HAVE_MPI AND PSD_MPIEXEC)
  add_executable(work_queue_mpi mpi/work_queue_mpi.cpp)
  target_link_libraries(work_queue_mpi PRIVATE psd_distributed psd_warnings)
  add_test(NAME mpi_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_test.sh $<TARGET_FILE:psd> ${PSD_MPIEXEC}
           $<TARGET_FILE:work_queue_mpi>)
  # two ranks of two threads on a two-core machine: alone, not beside another test
  set_tests_properties(mpi_test PROPERTIES RUN_SERIAL TRUE)
  # a sweep under mpirun stopped by SIGTERM, resumed on 2 ranks and on 1
  add_test(NAME mpi_resume_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/mpi_resume_test.sh $<TARGET_FILE:psd> ${PSD_MPIEXEC})
  set_tests_properties(mpi_resume_test PROPERTIES RUN_SERIAL TRUE)
endif()

# The build fingerprint that config.json and the unit cache record: it follows
# every edit of the library's code.
add_test(NAME fingerprint_test COMMAND bash ${PROJECT_SOURCE_DIR}/tests/build/fingerprint_test.sh ${PROJECT_SOURCE_DIR})
