// Static condensation solves exactly what the full factorisation solves,
// and reports what it cannot eliminate.
#include <array>
#include <random>

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include "libopt/solvers/condensed_lu.h"
#include "libopt/solvers/task_pool.h"

using namespace libopt;

namespace {

using Place = std::array<int, 4>;  // row, col, rows, cols

// The blocks at `places`, their values taken from the dense matrix d.
BlockSparseMatrix blocks_of(const Eigen::MatrixXd& d, const std::vector<Place>& places) {
  BlockSparseMatrix m(static_cast<int>(d.rows()));
  for (const Place& p : places) m.block(m.add_block(p[0], p[1], p[2], p[3])) = d.block(p[0], p[1], p[2], p[3]);
  return m;
}

// A collocation-like matrix: per interval, 3 local unknowns (the stages)
// in 3 local equations plus 2 coupled equations, tied to the coupled
// unknowns (2 per node) on both sides; two boundary rows at the ends. Its
// blocks: per interval, the local rows and the coupled rows against the
// left node, the stages and the right node.
struct Blocked {
  Eigen::MatrixXd dense;
  std::vector<Place> places;
  std::vector<LocalBlock> blocks;
  BlockSparseMatrix matrix() const { return blocks_of(dense, places); }
};

Blocked make_blocked(int intervals, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int node = 2, local = 3, per = node + local;
  const int n = intervals * per + node;
  Blocked out;
  out.dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < intervals; ++i) {
    const int left = i * per, stages = left + node;
    const int row = i * per;  // local rows first, then the coupled ones
    out.blocks.push_back({stages, row, local});
    for (int r = 0; r < per; ++r) {
      for (int c = 0; c < per + node; ++c) out.dense(row + r, left + c) = u(rng);
      out.dense(row + r, row + r) += 4.0;  // diagonally heavy: well conditioned
    }
    for (const auto& [r0, rows] : {std::pair{row, local}, std::pair{row + local, node}})
      for (const auto& [c0, cols] : {std::pair{left, node}, std::pair{stages, local}, std::pair{stages + local, node}})
        out.places.push_back({r0, c0, rows, cols});
  }
  for (int r = 0; r < node; ++r) {
    out.dense(n - node + r, r) = 1.0;
    out.dense(n - node + r, n - node + r) = 1.0;
  }
  out.places.push_back({n - node, 0, node, node});
  out.places.push_back({n - node, n - node, node, node});
  return out;
}

double scale(const Eigen::VectorXd& x) { return 1.0 + x.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("condensed LU: the block-eliminated solve matches the dense solve") {
  const Blocked m = make_blocked(12, 7);
  const BlockSparseMatrix a = m.matrix();
  CHECK(Eigen::MatrixXd(a.to_sparse()) == m.dense);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m.dense.rows(), -1.0, 2.0);
  const Eigen::VectorXd exact = m.dense.fullPivLu().solve(b);
  for (SparseLuBackend backend : {SparseLuBackend::kKlu, SparseLuBackend::kUmfpack}) {
    CondensedLu lu(m.blocks, backend);
    lu.analyze(a);
    REQUIRE(lu.factorize(a));
    const Eigen::VectorXd x = lu.solve(b);
    CHECK((x - exact).cwiseAbs().maxCoeff() < 1e-12 * scale(exact));
    // Same structure, new values: factorised again without a new analysis.
    const BlockSparseMatrix twice = blocks_of(2.0 * m.dense, m.places);
    REQUIRE(lu.factorize(twice));
    CHECK((lu.solve(b) - 0.5 * exact).cwiseAbs().maxCoeff() < 1e-12 * scale(exact));
  }
}

TEST_CASE("condensed LU on a pool: the same factors and solutions, bit for bit, as on one thread") {
  const Blocked m = make_blocked(25, 11);
  const BlockSparseMatrix a = m.matrix();
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(m.dense.rows(), 2.0, -3.0);
  CondensedLu alone(m.blocks, SparseLuBackend::kKlu);
  REQUIRE(alone.factorize(a));
  const Eigen::VectorXd x = alone.solve(b);
  CHECK((x - m.dense.fullPivLu().solve(b)).cwiseAbs().maxCoeff() < 1e-12 * scale(x));
  for (int threads : {2, 3}) {
    TaskPool pool(threads);
    CondensedLu shared(m.blocks, SparseLuBackend::kKlu);
    for (int repeat = 0; repeat < 3; ++repeat) {  // the structure analysed once, refactorised twice
      REQUIRE(shared.factorize(a, &pool));
      CHECK((shared.solve(b, &pool).array() == x.array()).all());
    }
  }
  // A singular block is reported from the pool with the serial message.
  Eigen::MatrixXd d = m.dense;
  const LocalBlock& k = m.blocks[17];
  d.block(k.first_equation, k.first_unknown, k.size, k.size).setZero();
  TaskPool pool(2);
  CondensedLu lu(m.blocks, SparseLuBackend::kKlu);
  CHECK_FALSE(lu.factorize(blocks_of(d, m.places), &pool));
  CHECK(lu.message() == "a condensed block is singular to working precision");
}

TEST_CASE("condensed LU: another structure is analysed again, without a call to analyze") {
  const Blocked small = make_blocked(4, 1), large = make_blocked(9, 2);
  CondensedLu lu(small.blocks, SparseLuBackend::kKlu);
  REQUIRE(lu.factorize(small.matrix()));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(small.dense.rows());
  CHECK((lu.solve(b) - small.dense.fullPivLu().solve(b)).cwiseAbs().maxCoeff() < 1e-12);
  // The same blocks split in two along their columns: other blocks, the
  // same matrix.
  std::vector<Place> split;
  for (const Place& p : small.places) {
    if (p[3] < 2) {
      split.push_back(p);
      continue;
    }
    split.push_back({p[0], p[1], p[2], 1});
    split.push_back({p[0], p[1] + 1, p[2], p[3] - 1});
  }
  REQUIRE(lu.factorize(blocks_of(small.dense, split)));
  CHECK((lu.solve(b) - small.dense.fullPivLu().solve(b)).cwiseAbs().maxCoeff() < 1e-12);
  CondensedLu other(large.blocks, SparseLuBackend::kKlu);
  REQUIRE(other.factorize(large.matrix()));
  const Eigen::VectorXd c = Eigen::VectorXd::Ones(large.dense.rows());
  CHECK((other.solve(c) - large.dense.fullPivLu().solve(c)).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("condensed LU: a singular block and a misdeclared block are reported") {
  Blocked m = make_blocked(4, 3);
  {
    // Zero the first block's local rows inside the block: singular A_ll.
    const LocalBlock& k = m.blocks[0];
    Eigen::MatrixXd d = m.dense;
    d.block(k.first_equation, k.first_unknown, k.size, k.size).setZero();
    CondensedLu lu(m.blocks, SparseLuBackend::kKlu);
    CHECK_FALSE(lu.factorize(blocks_of(d, m.places)));
    CHECK(lu.message().find("singular") != std::string::npos);
  }
  {
    // Block 1's equations declared as block 0's neighbours, block 0 cut
    // to one unknown: block 0's other stages then sit in block 1's rows.
    std::vector<LocalBlock> wrong = m.blocks;
    wrong[1].first_equation = wrong[0].first_equation + 1;
    wrong[0].size = 1;
    CondensedLu lu(wrong, SparseLuBackend::kKlu);
    lu.analyze(m.matrix());
    CHECK_FALSE(lu.factorize(m.matrix()));
    CHECK_FALSE(lu.message().empty());
  }
  {
    // One block across a local block's edge: the local rows and the
    // coupled rows of interval 0 as one block.
    std::vector<Place> across = m.places;
    across[0] = {0, 0, 5, 2};
    across.erase(across.begin() + 3);
    CondensedLu lu(m.blocks, SparseLuBackend::kKlu);
    CHECK_FALSE(lu.factorize(blocks_of(m.dense, across)));
    CHECK(lu.message().find("straddles") != std::string::npos);
  }
}

TEST_CASE("condensed LU: blocks outside the matrix or overlapping are reported, not written out of range") {
  const Blocked m = make_blocked(3, 5);
  const BlockSparseMatrix a = m.matrix();
  const int n = a.size();
  std::vector<LocalBlock> outside = m.blocks;
  outside.back().first_unknown = n - 1;
  std::vector<LocalBlock> overlapping = m.blocks;
  overlapping[1].first_unknown = overlapping[0].first_unknown + 1;
  for (const auto& blocks : {outside, overlapping}) {
    CondensedLu lu(blocks, SparseLuBackend::kKlu);
    lu.analyze(a);
    CHECK_FALSE(lu.factorize(a));
    CHECK_FALSE(lu.message().empty());
  }
  CondensedLu lu(outside, SparseLuBackend::kKlu);
  lu.factorize(a);
  CHECK(lu.message().find("outside") != std::string::npos);
  // A matrix block past the last row, and one of negative extent.
  for (const Place& bad : {Place{n - 1, 0, 2, 1}, Place{0, 0, -2, 3}}) {
    BlockSparseMatrix beyond = a;
    beyond.add_block(bad[0], bad[1], bad[2], bad[3]);
    CondensedLu past(m.blocks, SparseLuBackend::kKlu);
    CHECK_FALSE(past.factorize(beyond));
    CHECK(past.message().find("matrix block") != std::string::npos);
  }
}

TEST_CASE("condensed LU: scattered couplings (blocks in few, different rows and columns) solve exactly") {
  // Each block's unknowns appear in a random few coupled rows, a different
  // set per column, and its equations touch a random few coupled columns,
  // as 1 × 1 blocks, some of them twice (they add up): the index maps of
  // analyze must not rely on the collocation layout.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int local = 3, blocks = 6, coupled = 10;
  const int n = blocks * local + coupled;
  std::uniform_int_distribution<int> pick(0, coupled - 1);
  std::vector<LocalBlock> declared;
  BlockSparseMatrix a(n);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  auto add = [&](int r, int c, double v) {
    a.block(a.add_block(r, c, 1, 1))(0, 0) = v;
    dense(r, c) += v;
  };
  // Coupled unknowns and equations first (0 … coupled−1), then the blocks.
  for (int b = 0; b < blocks; ++b) declared.push_back({coupled + b * local, coupled + b * local, local});
  for (int i = 0; i < n; ++i) add(i, i, 6.0);
  for (const LocalBlock& k : declared) {
    const int id = a.add_block(k.first_equation, k.first_unknown, local, local);
    for (int i = 0; i < local; ++i)
      for (int j = 0; j < local; ++j) {
        const double v = u(rng);
        a.block(id)(i, j) = v;
        dense(k.first_equation + i, k.first_unknown + j) += v;
      }
    for (int i = 0; i < local; ++i)
      for (int e = 0; e < 2; ++e) {
        add(pick(rng), k.first_unknown + i, u(rng));   // A_gl: scattered rows
        add(k.first_equation + i, pick(rng), u(rng));  // A_lg: scattered columns
      }
  }
  for (int e = 0; e < 3 * coupled; ++e) add(pick(rng), pick(rng), u(rng));
  CHECK(Eigen::MatrixXd(a.to_sparse()) == dense);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, -1.0);
  const Eigen::VectorXd exact = dense.fullPivLu().solve(b);
  CondensedLu lu(declared, SparseLuBackend::kKlu);
  lu.analyze(a);
  REQUIRE(lu.factorize(a));
  CHECK((lu.solve(b) - exact).cwiseAbs().maxCoeff() < 1e-12 * scale(exact));
}
