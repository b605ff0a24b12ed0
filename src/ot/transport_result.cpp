#include "psd/ot/transport_result.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "psd/core/error.hpp"

namespace psd::ot {

std::string to_string(Status status) {
  switch (status) {
    case Status::kOptimal: return "optimal";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kNotConverged: return "not_converged";
  }
  return "unknown";
}

std::string TransportResult::brief() const {
  return fmt::format("status={} value={:.10g} objective={:.10g} marginal_error={:.2e} iterations={} seconds={:.4f}",
                     to_string(status), value, objective, marginal_error, iterations, seconds);
}

double marginal_error(const Matrix& plan, const Vector& a, const Vector& b) {
  const Vector rows = plan.rowwise().sum();
  const Vector cols = plan.colwise().sum().transpose();
  return std::max((rows - a).cwiseAbs().maxCoeff(), (cols - b).cwiseAbs().maxCoeff());
}

void finish_regularized(TransportResult& result, const char* solver, const Vector& a, const Vector& b,
                        const MatrixRef& cost, Vector f, Vector g, double regularization,
                        std::chrono::steady_clock::time_point start) {
  result.value = (result.plan.array() * cost.array()).sum();
  result.objective = result.value + regularization;
  result.row_dual = std::move(f);
  result.col_dual = std::move(g);
  result.marginal_error = marginal_error(result.plan, a, b);
  result.message = std::string(solver) + (result.status == Status::kOptimal
                                              ? ": marginals within tolerance"
                                              : ": iteration limit before the marginals converged");
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void validate_transport_inputs(const Vector& a, const Vector& b, const MatrixRef& cost, const char* who) {
  const std::string name(who);
  if (a.size() == 0 || b.size() == 0) throw InvalidArgument(name + ": marginals must be non-empty");
  if (cost.rows() != a.size() || cost.cols() != b.size())
    throw InvalidArgument(fmt::format("{}: cost is {}x{} but marginals have sizes {} and {}", name, cost.rows(),
                                      cost.cols(), a.size(), b.size()));
  // row by row: a strided view defeats Eigen's linear (vectorised) traversal
  for (Eigen::Index i = 0; i < cost.rows(); ++i) {
    const double* row = cost.row(i).data();
    bool finite = true;
#pragma omp simd reduction(&& : finite)
    for (Eigen::Index j = 0; j < cost.cols(); ++j) finite = finite && std::abs(row[j]) <= std::numeric_limits<double>::max();
    if (!finite) throw InvalidArgument(name + ": cost matrix has NaN or inf entries");
  }
  for (const Vector* v : {&a, &b}) {
    for (Eigen::Index i = 0; i < v->size(); ++i)
      if (!std::isfinite((*v)[i]) || (*v)[i] < 0)
        throw InvalidArgument(fmt::format("{}: marginal entry {} is {}, must be finite and >= 0", name, i, (*v)[i]));
  }
  const double sa = a.sum(), sb = b.sum();
  if (!(sa > 0) || !(sb > 0)) throw InvalidArgument(name + ": marginals must have positive mass");
  if (std::abs(sa - sb) > 1e-9 * std::max(sa, sb))
    throw InvalidArgument(fmt::format("{}: marginal totals differ ({} vs {})", name, sa, sb));
}

}  // namespace psd::ot
