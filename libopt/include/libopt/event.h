#pragma once
// An event: a phase boundary of a multi-phase problem (the start, an
// interface between two phases, or the end). The user states, at the event
// time t, as functions of the state just before (x⁻) and just after (x⁺)
// and the static parameters p:
//   constraints ψ(t, x⁻, x⁺, p) = 0   (boundary values, linkage with jumps)
//   cost        φ(t, x⁻, x⁺, p)        (end-point cost)
// At the start x⁻ is empty, at the end x⁺ is empty.
//
// A user event is any copyable type with
//   int num_constraints() const;
//   template <class T> void constraints(const T& t, const Vec<T>& x_minus,
//       const Vec<T>& x_plus, const Vec<T>& p, Vec<T>& psi) const;
// and optionally
//   template <class T> T cost(const T& t, const Vec<T>& x_minus,
//       const Vec<T>& x_plus, const Vec<T>& p) const;

#include <algorithm>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "libopt/autodiff.h"
#include "libopt/phase.h"

namespace libopt {

// Results of an event evaluation; derivative columns are v = (t, x⁻, x⁺, p).
struct EventEvaluation {
  Eigen::VectorXd psi;        // constraints
  Eigen::MatrixXd dpsi;       // ∂ψ/∂v
  double phi = 0.0;           // cost
  Eigen::RowVectorXd dphi;    // ∂φ/∂v
  Eigen::MatrixXd hessian;    // ∂²(w_φ φ + νᵀψ)/∂v²
  bool finite = true;
};

class EventModel {
 public:
  virtual ~EventModel() = default;
  virtual int num_constraints() const = 0;
  virtual bool has_cost() const = 0;
  // Evaluates ψ, φ and derivatives up to `order`; for kSecond the Hessian of
  // cost_weight·φ + nuᵀψ. Thread-safe.
  virtual void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                        const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                        const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                        double cost_weight, const Eigen::VectorXd* nu,
                        EventEvaluation* out) const = 0;
};

namespace internal {

template <class E, class = void>
struct HasEventCost : std::false_type {};
template <class E>
struct HasEventCost<E, std::void_t<decltype(std::declval<const E&>().cost(
                           std::declval<const double&>(), std::declval<const Vec<double>&>(),
                           std::declval<const Vec<double>&>(),
                           std::declval<const Vec<double>&>()))>> : std::true_type {};

bool all_finite(const EventEvaluation& e, DerivativeOrder order);  // as for phases (phase.h)

}  // namespace internal

template <class UserEvent>
class EventAdapter final : public EventModel {
 public:
  explicit EventAdapter(UserEvent event) : event_(std::move(event)) {}
  int num_constraints() const override { return event_.num_constraints(); }
  bool has_cost() const override { return internal::HasEventCost<UserEvent>::value; }

  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                const Eigen::Ref<const Eigen::VectorXd>& p, DerivativeOrder order,
                double cost_weight, const Eigen::VectorXd* nu,
                EventEvaluation* out) const override {
    // Derivatives in the smallest AD type for 1 + |x⁻| + |x⁺| + |p| variables
    // (an event type may declare kMaxAdVariables, as a phase type does).
    const int nv = static_cast<int>(1 + x_minus.size() + x_plus.size() + p.size());
    switch (order) {
      case DerivativeOrder::kValue:
        if (std::max({x_minus.size(), x_plus.size(), p.size(), Eigen::Index(num_constraints())}) <=
            kVecCapacity) {
          Vec<double> xm = x_minus, xp = x_plus, pv = p, psi;
          double phi = 0.0;
          call(t, xm, xp, pv, psi, phi);
          out->psi = psi;
          out->phi = phi;
        } else {
          // Beyond Vec<double>'s inline capacity: AD without derivatives.
          evaluate_ad<AdDyn1>(t, x_minus, x_plus, p, cost_weight, nu, out, /*values_only=*/true);
        }
        break;
      case DerivativeOrder::kFirst:
        internal::with_ad_type<1, internal::DeclaredAdVariables<UserEvent>::value>(nv, [&](auto s) {
          evaluate_ad<decltype(s)>(t, x_minus, x_plus, p, cost_weight, nu, out);
        });
        break;
      case DerivativeOrder::kSecond:
        internal::with_ad_type<2, internal::DeclaredAdVariables<UserEvent>::value>(nv, [&](auto s) {
          evaluate_ad<decltype(s)>(t, x_minus, x_plus, p, cost_weight, nu, out);
        });
        break;
    }
    out->finite = internal::all_finite(*out, order);
  }

 private:
  template <class T>
  void call(const T& t, const Vec<T>& xm, const Vec<T>& xp, const Vec<T>& p, Vec<T>& psi,
            T& phi) const {
    psi.resize(num_constraints());
    event_.constraints(t, xm, xp, p, psi);
    if constexpr (internal::HasEventCost<UserEvent>::value) {
      phi = event_.cost(t, xm, xp, p);
    } else {
      phi = T(0.0);
    }
  }

  template <class S>
  void evaluate_ad(double t, const Eigen::Ref<const Eigen::VectorXd>& x_minus,
                   const Eigen::Ref<const Eigen::VectorXd>& x_plus,
                   const Eigen::Ref<const Eigen::VectorXd>& p, double cost_weight,
                   const Eigen::VectorXd* nu, EventEvaluation* out,
                   bool values_only = false) const {
    const int nm = static_cast<int>(x_minus.size()), npl = static_cast<int>(x_plus.size()),
              np = static_cast<int>(p.size());
    const int nv = values_only ? 0 : 1 + nm + npl + np;
    internal::AdScratch<S, 1>& scratch = internal::AdScratch<S, 1>::get({nm, npl, np, num_constraints()});
    Vec<S>&xm = scratch.a, &xp = scratch.b, &ps = scratch.c, &psi = scratch.d;
    S &ts = scratch.s0, &phi = scratch.s1;
    xm.resize(nm);
    xp.resize(npl);
    ps.resize(np);
    int k = 0;
    const auto next = [&]() { return values_only ? -1 : k++; };
    internal::seed(ts, t, next(), nv);
    for (int i = 0; i < nm; ++i) internal::seed(xm(i), x_minus(i), next(), nv);
    for (int i = 0; i < npl; ++i) internal::seed(xp(i), x_plus(i), next(), nv);
    for (int i = 0; i < np; ++i) internal::seed(ps(i), p(i), next(), nv);
    call(ts, xm, xp, ps, psi, phi);
    for (int i = 0; i < psi.size(); ++i) internal::normalize(psi(i), nv);
    internal::normalize(phi, nv);
    const int nc = static_cast<int>(psi.size());
    out->psi.resize(nc);
    if (values_only) {
      for (int i = 0; i < nc; ++i) out->psi(i) = internal::ad_value(psi(i));
      out->phi = internal::ad_value(phi);
      return;
    }
    out->dpsi.resize(nc, nv);
    out->dphi.resize(nv);
    thread_local std::vector<double> row;  // keeps its capacity across events of other sizes
    row.resize(static_cast<size_t>(nv));
    for (int i = 0; i < nc; ++i) {
      out->psi(i) = internal::ad_value(psi(i));
      internal::ad_gradient(psi(i), nv, row.data());
      out->dpsi.row(i) = Eigen::Map<const Eigen::RowVectorXd>(row.data(), nv);
    }
    out->phi = internal::ad_value(phi);
    internal::ad_gradient(phi, nv, out->dphi.data());
    if constexpr (internal::kSecondOrder<S>) {
      S& sum = scratch.s2;
      internal::seed(sum, 0.0, -1, nv);
      if (cost_weight != 0.0) sum += cost_weight * phi;
      if (nu) {
        for (int i = 0; i < nc && i < nu->size(); ++i)
          if ((*nu)(i) != 0.0) sum += (*nu)(i) * psi(i);
      }
      internal::ad_hessian(sum, nv, out->hessian);
    }
  }

  UserEvent event_;
};

// Wraps a user event statement (see the top of this file).
template <class UserEvent>
std::shared_ptr<const EventModel> make_event(UserEvent event) {
  return std::make_shared<EventAdapter<UserEvent>>(std::move(event));
}

}  // namespace libopt
