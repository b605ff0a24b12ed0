#pragma once
// Eigen aliases used across psd. Cost matrices and transport plans are
// row-major (row i = imitator / source sample, column j = demonstration).
#include <Eigen/Core>

namespace psd {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace psd
