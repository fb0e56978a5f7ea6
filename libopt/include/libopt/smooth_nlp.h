#pragma once
// A small smooth constrained NLP stated independently of any solver:
//     minimise f(x)  subject to  c_i(x) = 0,  d_j(x) ≤ 0,  lower ≤ x ≤ upper,
// with exact gradients supplied by the problem. Problem modules state their
// parameter optimisations in this form (e.g. the stage-mass NLP) and any
// solver of this shape (libopt::nlopt_minimize) takes it, so neither knows
// the other.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace libopt {

// A smooth function of x; fills *gradient (resized by the caller to x.size())
// when gradient is not null.
using SmoothFunction = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)>;

struct SmoothConstraint {
  std::string name;          // used in reports ("delta_v", ...)
  SmoothFunction function;
  double tolerance = 1e-12;  // the solver's constraint tolerance for this function
};

struct SmoothNlp {
  SmoothFunction objective;
  std::vector<SmoothConstraint> equalities;    // c(x) = 0
  std::vector<SmoothConstraint> inequalities;  // d(x) ≤ 0
  Eigen::VectorXd lower;                       // empty: no lower bounds
  Eigen::VectorXd upper;                       // empty: no upper bounds
};

}  // namespace libopt
