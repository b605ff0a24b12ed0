#pragma once
// The parts of the psd extension module, one per area of the library.
#include <pybind11/pybind11.h>

namespace psd::python {

void bind_sample_set(pybind11::module_& m);  // SampleSet, read_csv, write_csv
void bind_transport(pybind11::module_& m);   // TransportResult, match, emd, emd2, sinkhorn
void bind_dominance(pybind11::module_& m);   // evaluate, subdominance_matrix, pareto_dominance, dominance_rate,
                                             // risk_profile, pss, bound
void bind_learning(pybind11::module_& m);    // fit (eq. 9), signal (Algorithm 1)
void bind_policy(pybind11::module_& m);      // GaussianMlpPolicy, Trajectory, the environments' core, training
void bind_stats(pybind11::module_& m);       // psd.stats: estimates over seeds, bootstrap intervals, exact tests, Holm

}  // namespace psd::python
