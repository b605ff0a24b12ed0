#pragma once
// Pluralistic stochastic subdominance, Definition 3.2 with beta_theta = 0:
//   PSS = max_{theta in [0,1]^K} OT_{[Delta r_theta]_+}(P_imitator, P_demos),
// computed as a certified bracket lower <= PSS <= upper.
#include <functional>
#include <string>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance {

struct PssOptions {
  long max_nodes = 200000;      // branch-and-bound regions bounded (K >= 3); each costs one sorted coupling,
                                // O((N + M) log(N + M) + V (N + M) K) with V = 2^(free coordinates) box
                                // vertices up to 10 free coordinates, V = 1 (a per-pair bound) beyond
  int random_starts = 64;       // seeded random theta tried for the initial lower bound (K >= 3)
  std::uint64_t seed = 0;       // seed of those random starts
  double tolerance = 1e-9;      // exact when upper - lower <= tolerance * (1 + upper)
  // called every `progress_every` bounded regions with (nodes, lower, upper)
  std::function<void(long, double, double)> on_progress = nullptr;
  long progress_every = 50;
  void validate() const;
};

struct PssResult {
  double lower = 0;    // OT value at `theta` (a feasible point: a valid lower bound)
  double upper = 0;    // certified upper bound (Lemma B.1 on regions of theta)
  Vector theta;        // best theta found, in [0,1]^K with max entry 1
  bool exact = false;  // upper - lower <= tolerance * (1 + upper)
  long nodes = 0;      // regions bounded
  std::string method;  // "k1", "k2-breakpoints" or "branch-and-bound"
};

// The one-theta objective OT_{[Delta r_theta]_+} by the sorted coupling
// (the hinge of a difference is convex). O((N + M) log(N + M)).
double pss_objective(const SampleSet& imitator, const SampleSet& demos, const Vector& theta, Sense sense);

// K = 1: exact at theta = 1 (the objective is positively homogeneous).
// K = 2: exact. On each face {theta_k = 1} the objective is convex between
// consecutive order changes of the imitator's (or the demos') scores, so its
// maximum is at such a change or an end; all are evaluated by a sweep.
// K >= 3: best-first branch and bound over boxes on the faces {theta_k = 1}.
// A box is bounded from the sorted coupling at its centre: by a Lipschitz
// constant of the objective (from the features' spread), then by the
// maximum over the box's vertices of that coupling's cost (an upper bound
// of the objective everywhere, and convex). A box is halved along the
// coordinate with the largest width times Lipschitz constant, and its
// children's sorts start from its orders. Lower bounds: the cube's vertices,
// seeded random directions, a pattern search from the best of them, and
// every box's centre. Within max_nodes the bracket is always valid; when
// the budget runs out before it closes, upper is also capped by Lemma B.1
// on the whole cube (one exact OT: matched subdominance with alpha = 1,
// beta = 0), so it never exceeds that certificate.
PssResult pluralistic_subdominance(const SampleSet& imitator, const SampleSet& demos, Sense sense,
                                   const PssOptions& options = {});

}  // namespace psd::dominance
