// The 6×6-block triangular solves of the near-contact preconditioner's subdomain factors
// (block_triangular_solve.hpp), against a dense Cholesky solve of the same matrix.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "mobility/block_triangular_solve.hpp"

namespace lubdyn {
namespace {

/// A random SPD matrix of `blocks` 6×6 blocks on a sparse block pattern (a ring plus random
/// chords, so that the factor fills in), as a dense matrix and its block mask.
struct BlockSystem {
  int blocks;
  Eigen::MatrixXd dense;
  std::vector<std::vector<char>> coupled;

  explicit BlockSystem(int count) : blocks(count), coupled(count, std::vector<char>(count, 0)) {
    std::mt19937 rng(11);
    std::normal_distribution<double> normal;
    std::uniform_int_distribution<int> pick(0, count - 1);
    dense = Eigen::MatrixXd::Zero(6 * count, 6 * count);
    const auto couple = [&](int i, int j) {
      if (i == j || coupled[i][j]) return;
      coupled[i][j] = coupled[j][i] = 1;
      // A pair term GᵀG on the 12 unknowns of (i, j): positive semi-definite, not symmetric
      // within its off-diagonal block, so a transposed block would show.
      Eigen::MatrixXd g(12, 12);
      for (Eigen::Index u = 0; u < g.size(); ++u) g.data()[u] = normal(rng);
      const Eigen::MatrixXd term = g.transpose() * g;
      const int at[2] = {6 * i, 6 * j};
      for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y) dense.block(at[x], at[y], 6, 6) += term.block(6 * x, 6 * y, 6, 6);
    };
    for (int i = 0; i < count; ++i) couple(i, (i + 1) % count);
    for (int k = 0; k < count; ++k) couple(pick(rng), pick(rng));
    dense += Eigen::MatrixXd::Identity(6 * count, 6 * count);  // the drag: λ_min ≥ 1
    for (int i = 0; i < count; ++i) coupled[i][i] = 1;
  }

  /// The lower triangle on the block pattern (every entry of a coupled block, zeros
  /// included), in CHOLMOD's stype = −1 form.
  cholmod_sparse* lower(cholmod_common* common) const {
    const int n = 6 * blocks;
    std::vector<int> colp(1, 0), rows;
    std::vector<double> values;
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i)
        if (coupled[i / 6][j / 6]) {
          rows.push_back(i);
          values.push_back(dense(i, j));
        }
      colp.push_back(static_cast<int>(rows.size()));
    }
    cholmod_sparse* a = cholmod_allocate_sparse(n, n, rows.size(), 1, 1, -1, CHOLMOD_REAL, common);
    std::copy(colp.begin(), colp.end(), static_cast<int*>(a->p));
    std::copy(rows.begin(), rows.end(), static_cast<int*>(a->i));
    std::copy(values.begin(), values.end(), static_cast<double*>(a->x));
    return a;
  }
};

/// A simplicial LLᵀ factor of `a` with the given scalar permutation, not postordered.
cholmod_factor* factor_with(cholmod_sparse* a, std::vector<int> permutation, cholmod_common* common) {
  common->nmethods = 1;
  common->method[0].ordering = CHOLMOD_GIVEN;
  common->postorder = 0;
  common->supernodal = CHOLMOD_SIMPLICIAL;
  common->final_ll = 1;
  cholmod_factor* f = cholmod_analyze_p(a, permutation.data(), nullptr, 0, common);
  if (f) cholmod_factorize(a, f, common);
  return f;
}

// Any permutation that moves whole blocks gives a factor of whole 6×6 blocks, which assign()
// takes; the block solve then equals a dense Cholesky solve of the unpermuted matrix.
// Tolerance: both are backward-stable solves with κ < 1e3 (asserted), so 1e-12 relative.
TEST(BlockTriangularSolve, MatchesDenseSolveUnderABlockPermutation) {
  const BlockSystem system(40);
  cholmod_common common;
  cholmod_start(&common);
  cholmod_sparse* a = system.lower(&common);
  std::vector<int> order(static_cast<std::size_t>(system.blocks));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  cholmod_factor* f = factor_with(a, mobility::block_permutation_for(order), &common);
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(common.status, CHOLMOD_OK);

  mobility::BlockTriangularSolve solve;
  ASSERT_TRUE(solve.assign(*f));
  const Eigen::Index n = 6 * system.blocks;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0).array().cos();
  Eigen::VectorXd x(n), work(n);
  solve.solve(b.data(), x.data(), work.data());
  const Eigen::VectorXd expected = system.dense.llt().solve(b);
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(system.dense).eigenvalues();
  ASSERT_LT(eigenvalues.maxCoeff() / eigenvalues.minCoeff(), 1e3) << "the tolerance below assumes κ < 1e3";
  EXPECT_LE((x - expected).norm(), 1e-12 * expected.norm());

  cholmod_free_factor(&f, &common);
  cholmod_free_sparse(&a, &common);
  cholmod_finish(&common);
}

// A permutation that splits a block (here: each block's six unknowns reversed) or a
// supernodal factor is declined, and the caller keeps CHOLMOD's own solve.
TEST(BlockTriangularSolve, DeclinesFactorsNotMadeOfBlocks) {
  const BlockSystem system(12);
  cholmod_common common;
  cholmod_start(&common);
  cholmod_sparse* a = system.lower(&common);
  std::vector<int> reversed(6 * static_cast<std::size_t>(system.blocks));
  for (int k = 0; k < system.blocks; ++k)
    for (int c = 0; c < 6; ++c) reversed[static_cast<std::size_t>(6 * k + c)] = 6 * k + 5 - c;
  cholmod_factor* f = factor_with(a, reversed, &common);
  ASSERT_NE(f, nullptr);
  mobility::BlockTriangularSolve solve;
  EXPECT_FALSE(solve.assign(*f));
  EXPECT_TRUE(solve.empty());
  cholmod_free_factor(&f, &common);

  std::vector<int> identity(6 * static_cast<std::size_t>(system.blocks));
  std::iota(identity.begin(), identity.end(), 0);
  common.supernodal = CHOLMOD_SUPERNODAL;
  common.method[0].ordering = CHOLMOD_GIVEN;
  f = cholmod_analyze_p(a, identity.data(), nullptr, 0, &common);
  ASSERT_NE(f, nullptr);
  cholmod_factorize(a, f, &common);
  EXPECT_FALSE(solve.assign(*f));
  cholmod_free_factor(&f, &common);
  cholmod_free_sparse(&a, &common);
  cholmod_finish(&common);
}

}  // namespace
}  // namespace lubdyn
