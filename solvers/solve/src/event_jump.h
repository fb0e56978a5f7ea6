#pragma once
// The state just after an interface event given the state just before it:
// x⁺ minimising ‖ψ̃(t, x⁻, x⁺)‖² (Gauss–Newton, minimum-norm steps in the
// scaled states, from the start value *x_plus). Rows of ψ that do not
// involve x⁺ (e.g. "the mass has reached its burnout value") are left as
// they are: they measure how far x⁻ is from the event, which the caller
// judges. Used to re-simulate through jumps and to build guesses.
#include <string>

#include <Eigen/Core>

#include "libopt/ocp.h"

namespace libopt {

bool solve_event_jump(const OcpProblem& problem, int event, double t, const Eigen::VectorXd& x_minus,
                      Eigen::VectorXd* x_plus, std::string* why);

}  // namespace libopt
