// Seeding and read-out of the dynamically sized AD scalar types (the
// fallback of PhaseAdapter and EventAdapter above the fixed sizes). Results built only from constants carry derivative vectors
// of size zero; they read as zero derivatives.
#include <cmath>

#include "libopt/event.h"
#include "libopt/phase.h"

namespace libopt::internal {
namespace {

template <class A1>
void seed_first(A1& s, double v, int index, int count) {
  s.value() = v;
  s.derivatives().setZero(count);
  if (index >= 0) s.derivatives()(index) = 1.0;
}

template <class A2, class A1>
void seed_second(A2& s, double v, int index, int count) {
  seed_first(s.value(), v, index, count);
  s.derivatives().resize(count);
  for (int j = 0; j < count; ++j) {
    seed_first(s.derivatives()(j), (j == index) ? 1.0 : 0.0, -1, count);
  }
}

template <class A1>
void gradient_first(const A1& s, int count, double* row) {
  const auto& d = s.derivatives();
  for (int j = 0; j < count; ++j) row[j] = (j < d.size()) ? d(j) : 0.0;
}

template <class A2>
void hessian_second(const A2& s, int count, Eigen::MatrixXd& h) {
  h.setZero(count, count);
  const auto& d = s.derivatives();
  for (int i = 0; i < count && i < d.size(); ++i) {
    const auto& di = d(i).derivatives();
    for (int j = 0; j < count && j < di.size(); ++j) h(i, j) = di(j);
  }
}

template <class Vector>
void fill_to(Vector& d, int count) {
  if (d.size() == count) return;
  const Eigen::Index old = d.size();
  d.conservativeResize(count);
  for (Eigen::Index j = old; j < count; ++j) d(j) = 0.0;
}

template <class A2>
void normalize_second(A2& s, int count) {
  fill_to(s.value().derivatives(), count);
  auto& d = s.derivatives();
  const Eigen::Index old = d.size();
  if (old != count) {
    d.conservativeResize(count);
    for (Eigen::Index j = old; j < count; ++j) d(j) = typename A2::Scalar(0.0);
  }
  for (Eigen::Index j = 0; j < count; ++j) fill_to(d(j).derivatives(), count);
}

// Σ 0·m_ij: exactly 0 when every entry is finite, NaN when one is not
// (0·∞ and 0·NaN are NaN, and NaN survives the sum). One vectorised pass
// per matrix and one test for the whole evaluation.
template <class M>
double zero_sum(const M& m) {
  return m.size() == 0 ? 0.0 : (m.array() * 0.0).sum();
}

}  // namespace

void seed(AdDyn1& s, double v, int index, int count) { seed_first(s, v, index, count); }
void seed(AdDyn2& s, double v, int index, int count) {
  seed_second<AdDyn2, AdDyn1>(s, v, index, count);
}
double ad_value(const AdDyn1& s) { return s.value(); }
double ad_value(const AdDyn2& s) { return s.value().value(); }
void ad_gradient(const AdDyn1& s, int count, double* row) { gradient_first(s, count, row); }
void ad_gradient(const AdDyn2& s, int count, double* row) {
  gradient_first(s.value(), count, row);
}
void ad_hessian(const AdDyn2& s, int count, Eigen::MatrixXd& h) { hessian_second(s, count, h); }

void normalize(AdDyn1& s, int count) { fill_to(s.derivatives(), count); }
void normalize(AdDyn2& s, int count) { normalize_second(s, count); }

bool all_finite(const PhaseEvaluation& e, DerivativeOrder order) {
  double z = zero_sum(e.f) + 0.0 * e.L + zero_sum(e.g);
  if (order != DerivativeOrder::kValue) z += zero_sum(e.df) + zero_sum(e.dL) + zero_sum(e.dg);
  if (order == DerivativeOrder::kSecond) z += zero_sum(e.hessian);
  return z == 0.0;
}

bool all_finite(const EventEvaluation& e, DerivativeOrder order) {
  double z = zero_sum(e.psi) + 0.0 * e.phi;
  if (order != DerivativeOrder::kValue) z += zero_sum(e.dpsi) + zero_sum(e.dphi);
  if (order == DerivativeOrder::kSecond) z += zero_sum(e.hessian);
  return z == 0.0;
}

}  // namespace libopt::internal
