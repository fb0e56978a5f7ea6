#pragma once
// A cold-start guess of the 3-D ascent (ascent3d.h): the planar model's
// first guess (guess.h: smooth climb to the target radius and circular
// speed, mass along its burn profile) flown in the inertial plane through
// the pad that has the target inclination, plus a velocity correction
// fading from the pad's actual (eastward) velocity to none at insertion as
// the planar speed grows (∝ 1 − (t/t_f)²), so that the velocity gained
// points along the Δv the orbit needs. It therefore meets the lift-off
// state and the target orbit exactly; in between it is only a shape. Controls: the thrust axis along the guess's
// acceleration minus gravity (no aerodynamics), as pitch and heading.
//
// Of the two planes through the pad with the target inclination (see
// AzimuthBranch), `branch` chooses one; the default, kNorthward, is
// deterministic for every inclination: the plane leaving the pad heading
// north of the east–west line. From the equator the two would be exact
// mirror images (z → −z); from 2.3° S they differ through the latitude
// offset only, so their optima are distinct local solutions of nearly
// equal cost (thesis configuration, 25°: m_f 2902.1998 kg northward,
// 2902.1699 kg southward, direct and indirect agreeing): a sweep must keep
// one branch throughout (or solve both and report both).
#include "libopt/guess.h"
#include "libopt/ocp.h"
#include "libopt/problems/vls/ascent3d.h"
#include "libopt/problems/vls/vehicle.h"

namespace libopt::vls {

// `problem` is make_problem_3d(c, options, inclination_rad, target_radius_m)
// (or a copy with other event-time guesses: the guess follows them). Throws
// std::invalid_argument when the problem does not fit the configuration.
Guess initial_guess_3d(const Configuration& c, const OcpProblem& problem, double inclination_rad,
                       double target_radius_m, const Ascent3dOptions& options = {},
                       AzimuthBranch branch = AzimuthBranch::kNorthward, int nodes_per_phase = 11);

}  // namespace libopt::vls
