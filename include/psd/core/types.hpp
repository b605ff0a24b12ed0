#pragma once
// Eigen aliases used across psd. Cost matrices and transport plans are
// row-major (row i = imitator / source sample, column j = demonstration).
#include <Eigen/Core>

namespace psd {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// A read-only row-major view: binds a Matrix, a block of one or a mapped
// buffer (a numpy array in the Python module) without copying.
using MatrixRef = Eigen::Ref<const Matrix>;

}  // namespace psd
