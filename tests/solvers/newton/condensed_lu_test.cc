// Static condensation solves exactly what the full factorisation solves,
// and reports what it cannot eliminate.
#include <random>

#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "libopt/solvers/condensed_lu.h"

using namespace libopt;

namespace {

// A collocation-like matrix: per interval, 3 local unknowns (the stages)
// in 3 local equations plus 2 coupled equations, tied to the coupled
// unknowns (2 per node) on both sides; two boundary rows at the ends.
struct Blocked {
  Eigen::SparseMatrix<double> a;
  std::vector<LocalBlock> blocks;
};

Blocked make_blocked(int intervals, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int node = 2, local = 3, per = node + local;
  const int n = intervals * per + node;
  std::vector<Eigen::Triplet<double>> t;
  Blocked out;
  for (int i = 0; i < intervals; ++i) {
    const int left = i * per, stages = left + node, right = left + per;
    const int row = i * per;  // local rows first, then the coupled ones
    out.blocks.push_back({stages, row, local});
    for (int r = 0; r < per; ++r) {
      for (int c = 0; c < per + node; ++c) t.emplace_back(row + r, left + c, u(rng));
      t.emplace_back(row + r, row + r, 4.0);  // diagonally heavy: well conditioned
    }
    (void)right;
  }
  for (int r = 0; r < node; ++r) {
    t.emplace_back(n - node + r, r, 1.0);
    t.emplace_back(n - node + r, n - node + r, 1.0);
  }
  out.a.resize(n, n);
  out.a.setFromTriplets(t.begin(), t.end());
  out.a.makeCompressed();
  return out;
}

}  // namespace

TEST_CASE("condensed LU: the block-eliminated solve matches the dense solve") {
  const Blocked m = make_blocked(12, 7);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m.a.rows(), -1.0, 2.0);
  const Eigen::VectorXd exact = Eigen::MatrixXd(m.a).fullPivLu().solve(b);
  for (SparseLuBackend backend : {SparseLuBackend::kKlu, SparseLuBackend::kUmfpack}) {
    CondensedLu lu(m.blocks, backend);
    lu.analyze(m.a);
    REQUIRE(lu.factorize(m.a));
    const Eigen::VectorXd x = lu.solve(b);
    CHECK((x - exact).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + exact.cwiseAbs().maxCoeff()));
    // Same pattern, new values: factorised again without a new analysis.
    Eigen::SparseMatrix<double> twice = m.a * 2.0;
    REQUIRE(lu.factorize(twice));
    CHECK((lu.solve(b) - 0.5 * exact).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + exact.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("condensed LU: a singular block and a misdeclared block are reported") {
  Blocked m = make_blocked(4, 3);
  {
    // Zero the first block's local rows inside the block: singular A_ll.
    Eigen::MatrixXd d(m.a);
    const LocalBlock& k = m.blocks[0];
    d.block(k.first_equation, k.first_unknown, k.size, k.size).setZero();
    Eigen::SparseMatrix<double> s = d.sparseView();
    s.makeCompressed();
    CondensedLu lu(m.blocks, SparseLuBackend::kKlu);
    lu.analyze(s);
    CHECK_FALSE(lu.factorize(s));
    CHECK(lu.message().find("singular") != std::string::npos);
  }
  {
    // Block 1's unknowns declared with block 0's equations' neighbours: its
    // unknowns then appear in another block's rows.
    std::vector<LocalBlock> wrong = m.blocks;
    wrong[1].first_equation = wrong[0].first_equation + 1;
    wrong[0].size = 1;
    CondensedLu lu(wrong, SparseLuBackend::kKlu);
    lu.analyze(m.a);
    CHECK_FALSE(lu.factorize(m.a));
    CHECK_FALSE(lu.message().empty());
  }
}

TEST_CASE("condensed LU: blocks outside the matrix or overlapping are reported, not written out of range") {
  const Blocked m = make_blocked(3, 5);
  std::vector<LocalBlock> outside = m.blocks;
  outside.back().first_unknown = static_cast<int>(m.a.rows()) - 1;
  std::vector<LocalBlock> overlapping = m.blocks;
  overlapping[1].first_unknown = overlapping[0].first_unknown + 1;
  for (const auto& blocks : {outside, overlapping}) {
    CondensedLu lu(blocks, SparseLuBackend::kKlu);
    lu.analyze(m.a);
    CHECK_FALSE(lu.factorize(m.a));
    CHECK_FALSE(lu.message().empty());
  }
  CondensedLu lu(outside, SparseLuBackend::kKlu);
  lu.analyze(m.a);
  lu.factorize(m.a);
  CHECK(lu.message().find("outside") != std::string::npos);
}

TEST_CASE("condensed LU: scattered couplings (blocks in few, different rows and columns) solve exactly") {
  // Each block's unknowns appear in a random few coupled rows, a different
  // set per column, and its equations touch a random few coupled columns:
  // the index maps of analyze must not rely on the collocation layout.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int local = 3, blocks = 6, coupled = 10;
  const int n = blocks * local + coupled;
  std::uniform_int_distribution<int> pick(0, coupled - 1);
  std::vector<LocalBlock> declared;
  std::vector<Eigen::Triplet<double>> t;
  // Coupled unknowns and equations first (0 … coupled−1), then the blocks.
  for (int b = 0; b < blocks; ++b) declared.push_back({coupled + b * local, coupled + b * local, local});
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 6.0);
  for (const LocalBlock& k : declared)
    for (int i = 0; i < local; ++i) {
      for (int j = 0; j < local; ++j) t.emplace_back(k.first_equation + i, k.first_unknown + j, u(rng));
      for (int e = 0; e < 2; ++e) {
        t.emplace_back(pick(rng), k.first_unknown + i, u(rng));   // A_gl: scattered rows
        t.emplace_back(k.first_equation + i, pick(rng), u(rng));  // A_lg: scattered columns
      }
    }
  for (int e = 0; e < 3 * coupled; ++e) t.emplace_back(pick(rng), pick(rng), u(rng));
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, -1.0);
  const Eigen::VectorXd exact = Eigen::MatrixXd(a).fullPivLu().solve(b);
  CondensedLu lu(declared, SparseLuBackend::kKlu);
  lu.analyze(a);
  REQUIRE(lu.factorize(a));
  CHECK((lu.solve(b) - exact).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + exact.cwiseAbs().maxCoeff()));
}
