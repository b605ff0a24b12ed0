# psd_core: Eigen only (sample sets, transport, dominance mathematics).
add_library(psd_core
  core/error.cpp
  core/rng.cpp
  core/sample_set.cpp
  core/sense.cpp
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
