#pragma once
// The parts of the psd extension module, one per area of the library.
#include <pybind11/pybind11.h>

#include "psd/core/interrupt.hpp"

namespace psd::python {

// The GIL released for a long call with Ctrl-C still heard: while it lives,
// the library's loops ask Python's signal handlers (at most every 20 ms,
// psd/core/interrupt.hpp) and stop with psd::Interrupted, which the module
// raises as KeyboardInterrupt. Construct it holding the GIL, in place of
// pybind11::gil_scoped_release.
class ReleasedGil {
 public:
  ReleasedGil();

 private:
  psd::ScopedInterruptCheck check_;
  pybind11::gil_scoped_release release_;
};

void bind_sample_set(pybind11::module_& m);  // SampleSet, read_csv, write_csv
void bind_transport(pybind11::module_& m);   // TransportResult, match, emd, emd2, sinkhorn
void bind_dominance(pybind11::module_& m);   // evaluate, subdominance_matrix, pareto_dominance, dominance_rate,
                                             // risk_profile, pss, bound
void bind_learning(pybind11::module_& m);    // fit (eq. 9), signal (Algorithm 1)
void bind_policy(pybind11::module_& m);      // GaussianMlpPolicy, Trajectory, the environments' core, training
void bind_stats(pybind11::module_& m);       // psd.stats: estimates over seeds, bootstrap intervals, exact tests, Holm

}  // namespace psd::python
