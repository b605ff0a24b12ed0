# psd_core: Eigen only (sample sets, transport, dominance mathematics).
add_library(psd_core
  core/error.cpp
  core/rng.cpp
  core/sample_set.cpp
  core/sense.cpp
  core/simplex.cpp
  core/parallel.cpp
  ot/transport_result.cpp
  ot/network_simplex.cpp
  ot/exact.cpp
)
target_include_directories(psd_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(psd_core PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads PRIVATE psd_warnings)
target_compile_options(psd_core PRIVATE -fopenmp-simd)
target_sources(psd_core PRIVATE
  ot/sinkhorn.cpp
  ot/quadratic.cpp
  ot/one_sided.cpp
  ot/sorted_1d.cpp
  dominance/subdominance.cpp
  dominance/pareto.cpp
  dominance/stochastic.cpp
  dominance/risk.cpp
  dominance/pss.cpp
  dominance/bound.cpp
)
target_sources(psd_core PRIVATE dominance/evaluation.cpp)

# psd_io: CSV and JSON files.
add_library(psd_io io/csv.cpp io/json.cpp)
target_link_libraries(psd_io PUBLIC psd_core nlohmann_json::nlohmann_json PRIVATE psd_warnings)

# psd_clp: COIN-OR Clp wrappers (LP / convex QP), used to cross-check solvers.
add_library(psd_clp solvers/clp_qp.cpp)
target_link_libraries(psd_clp PUBLIC psd_core PRIVATE PkgConfig::CLP psd_warnings)

# psd_grid: grid worlds, the fully realizable PSD learner and the grid baselines (Clp for the LPs).
add_library(psd_grid
  env/grid_world.cpp
  algo/fully_realizable_psd.cpp
  algo/common/grid_policy.cpp
  algo/lpal.cpp
  algo/bayesian_irl.cpp
  algo/broil.cpp
  algo/maxent_irl.cpp
  experiments/lava_world_data.cpp
)
target_link_libraries(psd_grid PUBLIC psd_core psd_io psd_clp PRIVATE psd_warnings)

# psd_plot: figures with PLplot's cairo drivers (PNG and SVG).
add_library(psd_plot plot/figure.cpp)
target_include_directories(psd_plot PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(psd_plot PUBLIC psd_core PRIVATE PkgConfig::PLPLOT psd_warnings)

# psd_experiments: the `psd reproduce` experiments.
add_library(psd_experiments experiments/lava_world.cpp experiments/lava_world_figures.cpp
  experiments/pointbot_data.cpp experiments/pointbot.cpp experiments/pointbot_figures.cpp experiments/policy_tables.cpp
  experiments/policy_runs.cpp experiments/policy_baselines.cpp)
target_link_libraries(psd_experiments PUBLIC psd_grid psd_policy_env psd_plot PRIVATE psd_warnings)

# psd_policy_env: the environment interface, Point Bot and rollouts (no libtorch).
add_library(psd_policy_env env/point_bot.cpp env/pointbot_demonstrator.cpp algo/common/rollout.cpp
  algo/common/mlp.cpp algo/common/gaussian_mlp.cpp algo/common/batched_rollout.cpp algo/common/psd_signal.cpp
  algo/behavior_cloning.cpp algo/common/checkpoint.cpp algo/psd_policy_gradient.cpp algo/ppo.cpp algo/gail.cpp algo/infogail_oracle.cpp)
target_link_libraries(psd_policy_env PUBLIC psd_core psd_io PRIVATE nlohmann_json::nlohmann_json psd_warnings)

# psd_mujoco: the MuJoCo Reacher (optional: needs libmujoco-dev).
if(mujoco_FOUND)
  add_library(psd_mujoco mujoco/reacher.cpp)
  target_include_directories(psd_mujoco PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(psd_mujoco PUBLIC psd_core PRIVATE mujoco::mujoco fmt::fmt psd_warnings)
endif()

# psd_learn: libtorch learners (SAC). Optional: needs libtorch-dev.
if(Torch_FOUND)
  add_library(psd_learn learn/sac.cpp)
  target_include_directories(psd_learn PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(psd_learn PUBLIC psd_core PRIVATE ${TORCH_LIBRARIES} psd_warnings)
endif()

# psd_reacher: the Reacher experts, demonstrations and experiment (libtorch + MuJoCo).
if(TARGET psd_learn AND TARGET psd_mujoco)
  add_library(psd_reacher experiments/reacher_data.cpp experiments/reacher.cpp)
  target_link_libraries(psd_reacher PUBLIC psd_experiments psd_learn psd_mujoco PRIVATE psd_warnings)
endif()
