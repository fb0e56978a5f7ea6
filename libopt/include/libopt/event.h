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

#include <memory>
#include <type_traits>
#include <utility>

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

void seed(AdDyn1& s, double v, int index, int count);
void seed(AdDyn2& s, double v, int index, int count);
double ad_value(const AdDyn1& s);
double ad_value(const AdDyn2& s);
void ad_gradient(const AdDyn1& s, int count, double* row);
void ad_gradient(const AdDyn2& s, int count, double* row);
void ad_hessian(const AdDyn2& s, int count, Eigen::MatrixXd& h);
bool all_finite(const EventEvaluation& e);
void normalize(AdDyn1& s, int count);
void normalize(AdDyn2& s, int count);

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
    switch (order) {
      case DerivativeOrder::kValue: {
        Vec<double> xm = x_minus, xp = x_plus, pv = p, psi;
        double phi = 0.0;
        call(t, xm, xp, pv, psi, phi);
        out->psi = psi;
        out->phi = phi;
        break;
      }
      case DerivativeOrder::kFirst:
        evaluate_ad<AdDyn1>(t, x_minus, x_plus, p, cost_weight, nu, out);
        break;
      case DerivativeOrder::kSecond:
        evaluate_ad<AdDyn2>(t, x_minus, x_plus, p, cost_weight, nu, out);
        break;
    }
    out->finite = internal::all_finite(*out);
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
                   const Eigen::VectorXd* nu, EventEvaluation* out) const {
    const int nm = static_cast<int>(x_minus.size()), npl = static_cast<int>(x_plus.size()),
              np = static_cast<int>(p.size());
    const int nv = 1 + nm + npl + np;
    Vec<S> xm(nm), xp(npl), ps(np), psi;
    S ts, phi;
    int k = 0;
    internal::seed(ts, t, k++, nv);
    for (int i = 0; i < nm; ++i) internal::seed(xm(i), x_minus(i), k++, nv);
    for (int i = 0; i < npl; ++i) internal::seed(xp(i), x_plus(i), k++, nv);
    for (int i = 0; i < np; ++i) internal::seed(ps(i), p(i), k++, nv);
    call(ts, xm, xp, ps, psi, phi);
    for (int i = 0; i < psi.size(); ++i) internal::normalize(psi(i), nv);
    internal::normalize(phi, nv);
    const int nc = static_cast<int>(psi.size());
    out->psi.resize(nc);
    out->dpsi.resize(nc, nv);
    out->dphi.resize(nv);
    Eigen::Matrix<double, 1, Eigen::Dynamic> row(nv);
    for (int i = 0; i < nc; ++i) {
      out->psi(i) = internal::ad_value(psi(i));
      internal::ad_gradient(psi(i), nv, row.data());
      out->dpsi.row(i) = row;
    }
    out->phi = internal::ad_value(phi);
    internal::ad_gradient(phi, nv, out->dphi.data());
    if constexpr (std::is_same_v<S, AdDyn2>) {
      S sum;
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
