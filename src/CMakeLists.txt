include(GNUInstallDirs)

# One library per folder of include/psd and src/, each linking what its own
# sources use (exported as psd::<folder>): a program that needs eq. (8) links
# psd::dominance and gets neither MPI, MuJoCo, PLplot nor Clp. Two targets
# stand apart from their folder, each to keep an optional dependency where
# it is used: psd::distributed (core/distributed.cpp, the one user of MPI)
# and psd::reacher (the MuJoCo experiments of experiments/).

# psd::core: sample sets, random numbers, senses, the LP simplex, the work
# queue, files (Eigen, fmt, threads).
# The build fingerprint (psd/core/version.hpp): regenerated whenever a source,
# header or CMake file of the library changes (cmake/fingerprint.cmake).
file(GLOB_RECURSE PSD_FINGERPRINTED CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/src/*.txt
  ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/cmake/*.cmake ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
set(PSD_FINGERPRINT_CPP ${PROJECT_BINARY_DIR}/generated/build_fingerprint.cpp)
set(PSD_FINGERPRINT_CONFIG
  "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}; ${CMAKE_BUILD_TYPE}; flags '${CMAKE_CXX_FLAGS}'; native ${PSD_NATIVE}; sanitize '${PSD_SANITIZE}'; fuzz ${PSD_FUZZ}; mpi ${PSD_HAVE_MPI}")
add_custom_command(OUTPUT ${PSD_FINGERPRINT_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PSD_FINGERPRINT_CPP}
          "-DCONFIG_TEXT=${PSD_FINGERPRINT_CONFIG}" -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/fingerprint.cmake
  DEPENDS ${PSD_FINGERPRINTED}
  COMMENT "psd: build fingerprint of the sources"
  VERBATIM)

add_library(psd_core
  ${PSD_FINGERPRINT_CPP}
  core/sha256.cpp
  core/error.cpp
  core/rng.cpp
  core/sample_set.cpp
  core/sense.cpp
  core/simplex.cpp
  core/parallel.cpp
  core/file.cpp
  core/interrupt.cpp
)
target_include_directories(psd_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(psd_core PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads PRIVATE $<BUILD_INTERFACE:psd_warnings>)
# -march=native is part of the interface: Eigen's fixed-size types and their
# alignment follow the vector width, so everything that shares Eigen objects
# with psd (our targets, a find_package(psd) consumer) compiles with it too.
if(PSD_NATIVE)
  target_compile_options(psd_core PUBLIC -march=native)
endif()

# psd::distributed: ranks, collectives and the shared work queue under
# mpirun (one process without MPI).
add_library(psd_distributed core/distributed.cpp)
target_link_libraries(psd_distributed PUBLIC psd_core PRIVATE $<BUILD_INTERFACE:psd_warnings>)
if(PSD_HAVE_MPI)
  # private: no psd header includes mpi.h; the static library's users link MPI too
  target_link_libraries(psd_distributed PRIVATE MPI::MPI_CXX)
  target_compile_definitions(psd_distributed PRIVATE PSD_HAVE_MPI)
endif()

# psd::ot: exact (network simplex), entropic, quadratic, one-sided and 1-D transport.
add_library(psd_ot ot/transport_result.cpp ot/network_simplex.cpp ot/exact.cpp ot/sinkhorn.cpp ot/sinkhorn_newton.cpp
  ot/quadratic.cpp ot/one_sided.cpp ot/sorted_1d.cpp)
target_link_libraries(psd_ot PUBLIC psd_core PRIVATE $<BUILD_INTERFACE:psd_warnings>)
target_compile_options(psd_ot PRIVATE -fopenmp-simd)

# psd::dominance: subdominance (eq. 7), its matching (eq. 8), Pareto and
# stochastic dominance, risk measures, PSS, the bound and the certificate.
add_library(psd_dominance dominance/subdominance.cpp dominance/match.cpp dominance/pareto.cpp dominance/stochastic.cpp
  dominance/risk.cpp dominance/pss.cpp dominance/bound.cpp dominance/certificate.cpp dominance/evaluation.cpp)
target_link_libraries(psd_dominance PUBLIC psd_ot PRIVATE $<BUILD_INTERFACE:psd_warnings>)
target_compile_options(psd_dominance PRIVATE -fopenmp-simd)

# psd::stats: estimates over seeds with bootstrap intervals, exact tests and
# Holm's correction (Table 2's claims, psd aggregate, psd.stats).
add_library(psd_stats stats/stats.cpp)
target_link_libraries(psd_stats PUBLIC psd_core PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd::io: CSV and JSON files.
add_library(psd_io io/csv.cpp io/json.cpp io/plan.cpp)
target_link_libraries(psd_io PUBLIC psd_dominance nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd::clp: COIN-OR Clp wrappers (LP / convex QP): LPAL's and BROIL's programs, and the solvers' cross-checks.
add_library(psd_clp solvers/clp_qp.cpp)
target_link_libraries(psd_clp PUBLIC psd_core PRIVATE PkgConfig::CLP $<BUILD_INTERFACE:psd_warnings>)

# psd::env: the environment interface, trajectories, the grid worlds and Point Bot.
add_library(psd_env env/grid_world.cpp env/point_bot.cpp env/pointbot_demonstrator.cpp env/trajectory.cpp)
target_link_libraries(psd_env PUBLIC psd_core PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd::algo: the learners: eq. (9), the grid baselines, behaviour cloning,
# Algorithm 1 (data-parallel under MPI), PPO, GAIL / RAIL / InfoGAIL*, SAC.
add_library(psd_algo
  algo/fully_realizable_psd.cpp algo/common/grid_policy.cpp algo/lpal.cpp algo/bayesian_irl.cpp algo/broil.cpp algo/maxent_irl.cpp
  algo/common/mlp.cpp algo/common/gaussian_mlp.cpp algo/common/batched_rollout.cpp algo/common/psd_signal.cpp
  algo/behavior_cloning.cpp algo/common/checkpoint.cpp algo/psd_policy_gradient.cpp algo/ppo.cpp algo/gail.cpp
  algo/infogail_oracle.cpp algo/sac.cpp)
# Clp: the LPs and QPs of LPAL and BROIL (grid_policy.hpp names its programs)
target_link_libraries(psd_algo PUBLIC psd_env psd_dominance psd_distributed psd_clp nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd::plot: figures with PLplot's cairo drivers (PNG and SVG).
add_library(psd_plot plot/figure.cpp)
target_link_libraries(psd_plot PUBLIC psd_core PRIVATE PkgConfig::PLPLOT $<BUILD_INTERFACE:psd_warnings>)

# psd::experiments: the `psd reproduce` experiments and `psd study`.
add_library(psd_experiments experiments/lava_world_data.cpp experiments/lava_world.cpp experiments/lava_world_figures.cpp
  experiments/pointbot_data.cpp experiments/pointbot.cpp experiments/pointbot_figures.cpp experiments/policy_tables.cpp
  experiments/policy_runs.cpp experiments/policy_baselines.cpp experiments/policy_units.cpp experiments/table2_learners.cpp experiments/policy_experiment.cpp
  experiments/demonstrations.cpp experiments/demonstration_statistics.cpp experiments/readings.cpp experiments/table2_claims.cpp
  experiments/unit_cache.cpp experiments/study.cpp experiments/train.cpp experiments/run_config.cpp experiments/registry.cpp experiments/aggregate.cpp)
target_link_libraries(psd_experiments PUBLIC psd_algo psd_io psd_plot psd_stats PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd::mujoco: the MuJoCo Reacher (optional: needs libmujoco-dev).
if(mujoco_FOUND)
  add_library(psd_mujoco mujoco/reacher.cpp)
  target_link_libraries(psd_mujoco PUBLIC psd_env PRIVATE mujoco::mujoco fmt::fmt $<BUILD_INTERFACE:psd_warnings>)
endif()

# psd::reacher: the Reacher experts, demonstrations and experiment (MuJoCo).
if(TARGET psd_mujoco)
  add_library(psd_reacher experiments/reacher_data.cpp experiments/reacher.cpp)
  target_link_libraries(psd_reacher PUBLIC psd_experiments psd_mujoco PRIVATE $<BUILD_INTERFACE:psd_warnings>)
endif()

# psd::environments: psd's own environments in the registry (Point Bot, and
# the Reacher when MuJoCo is there): the one place that lists them.
add_library(psd_environments experiments/builtin_environments.cpp)
target_link_libraries(psd_environments PUBLIC psd_experiments PRIVATE $<BUILD_INTERFACE:psd_warnings>)
if(TARGET psd_reacher)
  target_link_libraries(psd_environments PUBLIC psd_reacher)
  target_compile_definitions(psd_environments PRIVATE PSD_WITH_REACHER)
endif()

# exported as psd::<name without the psd_ prefix>
set(PSD_LIBRARIES psd_core psd_distributed psd_ot psd_dominance psd_stats psd_io psd_clp psd_env psd_algo psd_plot psd_experiments)
if(TARGET psd_reacher)
  list(APPEND PSD_LIBRARIES psd_mujoco psd_reacher)
endif()
list(APPEND PSD_LIBRARIES psd_environments)
foreach(lib ${PSD_LIBRARIES})
  string(REGEX REPLACE "^psd_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
  add_library(psd::${export_name} ALIAS ${lib})
endforeach()
set(PSD_LIBRARIES ${PSD_LIBRARIES} PARENT_SCOPE)
