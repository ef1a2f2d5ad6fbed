#pragma once
// The functor shape Eigen's unsupported LevenbergMarquardt + NumericalDiff expect (private to
// src/perception): derive, set the sizes, write operator()(x, residuals).

#include <Eigen/Core>

namespace ropewrap::perception::detail {

struct DynamicResidual {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
};

}  // namespace ropewrap::perception::detail
