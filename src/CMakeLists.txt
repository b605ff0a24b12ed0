include(GNUInstallDirs)

# psd_core: Eigen only (sample sets, transport, dominance mathematics).
add_library(psd_core
  core/error.cpp
  core/rng.cpp
  core/sample_set.cpp
  core/sense.cpp
  core/simplex.cpp
  core/parallel.cpp
  core/distributed.cpp
  core/file.cpp
  ot/transport_result.cpp
  ot/network_simplex.cpp
  ot/exact.cpp
)
target_include_directories(psd_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(psd_core PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads PRIVATE $<BUILD_INTERFACE:psd_warnings>)
target_compile_options(psd_core PRIVATE -fopenmp-simd)
if(PSD_HAVE_MPI)
  # private: no psd header includes mpi.h; the static library's users link MPI too
  target_link_libraries(psd_core PRIVATE MPI::MPI_CXX)
  target_compile_definitions(psd_core PRIVATE PSD_HAVE_MPI)
endif()
# -march=native is part of the interface: Eigen's fixed-size types and their
# alignment follow the vector width, so everything that shares Eigen objects
# with psd (our targets, a find_package(psd) consumer) compiles with it too.
if(PSD_NATIVE)
  target_compile_options(psd_core PUBLIC -march=native)
endif()
target_sources(psd_core PRIVATE
  ot/sinkhorn.cpp
  ot/sinkhorn_newton.cpp
  ot/quadratic.cpp
  ot/one_sided.cpp
  ot/sorted_1d.cpp
  dominance/subdominance.cpp
  dominance/match.cpp
  dominance/pareto.cpp
  dominance/stochastic.cpp
  dominance/risk.cpp
  dominance/pss.cpp
  dominance/bound.cpp
  dominance/certificate.cpp
)
target_sources(psd_core PRIVATE dominance/evaluation.cpp)

# psd_io: CSV and JSON files.
add_library(psd_io io/csv.cpp io/json.cpp)
target_link_libraries(psd_io PUBLIC psd_core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd_clp: COIN-OR Clp wrappers (LP / convex QP), used to cross-check solvers.
add_library(psd_clp solvers/clp_qp.cpp)
target_link_libraries(psd_clp PUBLIC psd_core PRIVATE PkgConfig::CLP $<BUILD_INTERFACE:psd_warnings>)

# psd_grid: grid worlds, the fully realizable PSD learner and the grid baselines (Clp for the LPs).
add_library(psd_grid
  env/grid_world.cpp
  algo/fully_realizable_psd.cpp
  algo/common/grid_policy.cpp
  algo/lpal.cpp
  algo/bayesian_irl.cpp
  algo/broil.cpp
  algo/maxent_irl.cpp
)
target_link_libraries(psd_grid PUBLIC psd_core psd_io psd_clp PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd_plot: figures with PLplot's cairo drivers (PNG and SVG).
add_library(psd_plot plot/figure.cpp)
target_link_libraries(psd_plot PUBLIC psd_core PRIVATE PkgConfig::PLPLOT $<BUILD_INTERFACE:psd_warnings>)

# psd_experiments: the `psd reproduce` experiments.
add_library(psd_experiments experiments/lava_world_data.cpp experiments/lava_world.cpp experiments/lava_world_figures.cpp
  experiments/pointbot_data.cpp experiments/pointbot.cpp experiments/pointbot_figures.cpp experiments/policy_tables.cpp
  experiments/policy_runs.cpp experiments/policy_baselines.cpp experiments/policy_units.cpp experiments/policy_experiment.cpp experiments/demonstrations.cpp
  experiments/demonstration_statistics.cpp experiments/readings.cpp experiments/table2_claims.cpp
  experiments/unit_cache.cpp experiments/study.cpp)
target_link_libraries(psd_experiments PUBLIC psd_grid psd_policy_env psd_plot PRIVATE $<BUILD_INTERFACE:psd_warnings>)

# psd_policy_env: the environment interface, Point Bot, rollouts and the policy learners (BC, Algorithm 1, PPO, GAIL, SAC).
add_library(psd_policy_env env/point_bot.cpp env/pointbot_demonstrator.cpp env/trajectory.cpp
  algo/common/mlp.cpp algo/common/gaussian_mlp.cpp algo/common/batched_rollout.cpp algo/common/psd_signal.cpp
  algo/behavior_cloning.cpp algo/common/checkpoint.cpp algo/psd_policy_gradient.cpp algo/ppo.cpp algo/gail.cpp algo/infogail_oracle.cpp
  algo/sac.cpp)
target_link_libraries(psd_policy_env PUBLIC psd_core psd_io PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:psd_warnings>)

# psd_mujoco: the MuJoCo Reacher (optional: needs libmujoco-dev).
if(mujoco_FOUND)
  add_library(psd_mujoco mujoco/reacher.cpp)
  target_link_libraries(psd_mujoco PUBLIC psd_core PRIVATE mujoco::mujoco fmt::fmt $<BUILD_INTERFACE:psd_warnings>)
endif()

# psd_reacher: the Reacher experts, demonstrations and experiment (MuJoCo).
if(TARGET psd_mujoco)
  add_library(psd_reacher experiments/reacher_data.cpp experiments/reacher.cpp)
  target_link_libraries(psd_reacher PUBLIC psd_experiments psd_mujoco PRIVATE $<BUILD_INTERFACE:psd_warnings>)
endif()

# exported names: psd::core, psd::io, psd::clp, psd::grid, psd::plot, psd::policy, psd::experiments (+ psd::mujoco, psd::reacher)
set(PSD_LIBRARIES psd_core psd_io psd_clp psd_grid psd_plot psd_policy_env psd_experiments)
if(TARGET psd_reacher)
  list(APPEND PSD_LIBRARIES psd_mujoco psd_reacher)
endif()
foreach(lib ${PSD_LIBRARIES})
  string(REGEX REPLACE "^psd_" "" export_name ${lib})
  if(lib STREQUAL "psd_policy_env")
    set(export_name policy)
  endif()
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
  add_library(psd::${export_name} ALIAS ${lib})
endforeach()
set(PSD_LIBRARIES ${PSD_LIBRARIES} PARENT_SCOPE)
