// The subdomain split of the near-contact preconditioner (subdomain_partition.hpp) and the
// additive Schwarz preconditioner built on it (near_contact_preconditioner.hpp), each checked
// against an independent construction from its definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "lubdyn/mobility/subdomain_partition.hpp"
#include "lubdyn/model/suspension_model.hpp"
#include "lubdyn/simulation/initial_state.hpp"
#include "mobility/near_contact_preconditioner.hpp"
#include "test_helpers.hpp"

namespace lubdyn {
namespace {

using geometry::NeighbourPair;

/// Nearest-neighbour pairs of a periodic n×n×n simple cubic lattice (6 per site).
std::vector<NeighbourPair> lattice_pairs(int n) {
  std::vector<NeighbourPair> pairs;
  const auto site = [n](int x, int y, int z) { return ((x + n) % n) + n * (((y + n) % n) + n * ((z + n) % n)); };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int b : {site(x + 1, y, z), site(x, y + 1, z), site(x, y, z + 1)}) {
          const int a = site(x, y, z);
          pairs.push_back({std::min(a, b), std::max(a, b)});
        }
  return pairs;
}

// Every site gets a subdomain 0..S−1; each subdomain is connected through the pairs (the
// breadth-first growth and the merge of fragments into a neighbour both keep that); none is a
// fragment below target/4 (they are merged), and none more than twice the target (a
// subdomain absorbs only fragments, each < target/4, and in practice few). Same pairs, same answer.
TEST(SubdomainPartition, LatticeSplitsIntoConnectedSubdomainsOfAboutTargetSize) {
  const int n = 10, sites = n * n * n, target = 100;
  const auto pairs = lattice_pairs(n);
  const std::vector<int> domain = mobility::grow_subdomains(sites, pairs, target);
  ASSERT_EQ(domain.size(), static_cast<std::size_t>(sites));
  const int count = *std::max_element(domain.begin(), domain.end()) + 1;
  EXPECT_GE(count, sites / (2 * target));
  EXPECT_LE(count, sites / (target / 4));
  std::vector<int> size(static_cast<std::size_t>(count), 0);
  for (int d : domain) {
    ASSERT_GE(d, 0);
    ++size[static_cast<std::size_t>(d)];
  }
  for (int s : size) {
    EXPECT_GE(s, target / 4);
    EXPECT_LE(s, 2 * target);
  }
  // Connectivity: a breadth-first search inside each subdomain reaches all of it.
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(sites));
  for (const auto& p : pairs) {
    adjacent[static_cast<std::size_t>(p.i)].push_back(p.j);
    adjacent[static_cast<std::size_t>(p.j)].push_back(p.i);
  }
  std::vector<char> seen(static_cast<std::size_t>(sites), 0);
  for (int d = 0; d < count; ++d) {
    const int start = static_cast<int>(std::find(domain.begin(), domain.end(), d) - domain.begin());
    std::vector<int> queue{start};
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (int v : adjacent[static_cast<std::size_t>(queue[head])])
        if (!seen[static_cast<std::size_t>(v)] && domain[static_cast<std::size_t>(v)] == d) {
          seen[static_cast<std::size_t>(v)] = 1;
          queue.push_back(v);
        }
    EXPECT_EQ(static_cast<int>(queue.size()), size[static_cast<std::size_t>(d)]) << "subdomain " << d;
  }
  EXPECT_EQ(mobility::grow_subdomains(sites, pairs, target), domain);
}

TEST(SubdomainPartition, TargetZeroOrAtLeastNGivesOneSubdomain) {
  const auto pairs = lattice_pairs(4);
  for (int target : {0, 64, 1000}) {
    const auto domain = mobility::grow_subdomains(64, pairs, target);
    EXPECT_TRUE(std::all_of(domain.begin(), domain.end(), [](int d) { return d == 0; })) << target;
  }
}

/// The resistance matrix of N = 95 at φ = 0.4 in a box of 10 after overlap removal (many
/// lubricated pairs, some in contact), assembled at strain 0.3.
model::SuspensionModel assembled_test_system() {
  const double l = 10.0, strain = 0.3;
  auto x = simulation::random_sequential_placement(95, l, 0.8, 7).positions;
  simulation::remove_overlaps(x, l, 2 * (2e-3 - 1e-4));
  const int n = static_cast<int>(x.size() / 3);
  model::SuspensionModel m(geometry::ShearBox::lees_edwards(l), n, testing::paper_parameters(2e-3, 0.5));
  m.initialize_contacts(strain, x.data());
  m.assemble(strain, x.data());
  return m;
}

Eigen::VectorXd random_vector(Eigen::Index size) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Eigen::VectorXd r(size);
  for (Eigen::Index k = 0; k < size; ++k) r[k] = normal(rng);
  return r;
}

/// P and the extended subdomains of the near-contact preconditioner, built here from their
/// definition: P = block diagonal of A + the blocks of the pairs with h < 2 × coupling gap
/// (the pattern at a fresh build); subdomain s = the particles grow_subdomains puts in s plus
/// every particle coupled to one of them, as lists of unknowns (6 per particle, ascending).
struct DenseSchwarz {
  Eigen::MatrixXd p;
  std::vector<std::vector<int>> unknowns;  // per subdomain
  std::size_t copies = 0;                  // Σ_s particles in s

  DenseSchwarz(const mobility::ResistanceMatrix& a, double coupling_gap, int target) {
    const int n = a.particles();
    const Eigen::MatrixXd dense = Eigen::MatrixXd(a.matrix());
    p = Eigen::MatrixXd::Zero(6 * n, 6 * n);
    for (int i = 0; i < n; ++i) p.block<6, 6>(6 * i, 6 * i) = dense.block<6, 6>(6 * i, 6 * i);
    const auto pairs = a.pairs();
    std::vector<std::pair<int, int>> coupled;
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (a.pair_gap(k) < 2.0 * coupling_gap) {
        const int i = pairs[k].i, j = pairs[k].j;
        p.block<6, 6>(6 * i, 6 * j) = dense.block<6, 6>(6 * i, 6 * j);
        p.block<6, 6>(6 * j, 6 * i) = dense.block<6, 6>(6 * j, 6 * i);
        coupled.emplace_back(i, j);
      }
    const std::vector<int> core = mobility::grow_subdomains(n, pairs, target);
    const int count = *std::max_element(core.begin(), core.end()) + 1;
    std::vector<std::set<int>> members(static_cast<std::size_t>(count));
    for (int i = 0; i < n; ++i) members[static_cast<std::size_t>(core[static_cast<std::size_t>(i)])].insert(i);
    for (const auto& [i, j] : coupled) {
      members[static_cast<std::size_t>(core[static_cast<std::size_t>(i)])].insert(j);
      members[static_cast<std::size_t>(core[static_cast<std::size_t>(j)])].insert(i);
    }
    for (const auto& set : members) {
      copies += set.size();
      auto& dof = unknowns.emplace_back();
      for (int i : set)
        for (int c = 0; c < 6; ++c) dof.push_back(6 * i + c);
    }
  }

  /// P_s⁻¹ (R_s v) by a dense Cholesky of the principal submatrix, as a full-length vector.
  Eigen::VectorXd subdomain_solve(std::size_t s, const Eigen::VectorXd& v) const {
    const auto& dof = unknowns[s];
    const auto size = static_cast<Eigen::Index>(dof.size());
    Eigen::MatrixXd ps(size, size);
    Eigen::VectorXd vs(size);
    for (Eigen::Index u = 0; u < size; ++u) {
      vs[u] = v[dof[static_cast<std::size_t>(u)]];
      for (Eigen::Index w = 0; w < size; ++w) ps(u, w) = p(dof[static_cast<std::size_t>(u)], dof[static_cast<std::size_t>(w)]);
    }
    const Eigen::VectorXd zs = ps.llt().solve(vs);
    Eigen::VectorXd full = Eigen::VectorXd::Zero(v.size());
    for (Eigen::Index u = 0; u < size; ++u) full[dof[static_cast<std::size_t>(u)]] = zs[u];
    return full;
  }
};

// apply() of the preconditioner with subdomains equals Σ_s R_sᵀ P_s⁻¹ R_s r computed here from
// the definition: P = block diagonal of A + the blocks of the pairs with h < 2 × coupling gap
// (the pattern at a fresh build), subdomain s = the particles grow_subdomains puts in s plus
// every particle coupled to one of them, P_s the principal submatrix of P on s, inverted by a
// dense Cholesky. Tolerance: both sides are backward-stable solves of SPD systems with
// κ(P_s) ≤ ~1e5 (drag ≥ 1, the tightest squeeze ≈ 1/(2h) at h ≈ 2(ε − δ)), so they agree to
// κ × 1e-16 × a few ≈ 1e-10 relative.
TEST(NearContactPreconditioner, SubdomainsGiveAdditiveSchwarzOfPrincipalSubmatrices) {
  const double coupling_gap = 0.05;
  const int target = 20;
  const model::SuspensionModel m = assembled_test_system();
  const mobility::ResistanceMatrix& a = m.resistance();
  const int n = a.particles();
  const DenseSchwarz schwarz(a, coupling_gap, target);
  ASSERT_GE(schwarz.unknowns.size(), 3u) << "the test needs several subdomains";
  ASSERT_GT(schwarz.copies, static_cast<std::size_t>(n)) << "the subdomains must overlap for the test to mean something";

  const Eigen::VectorXd r = random_vector(6 * n);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(6 * n);
  for (std::size_t s = 0; s < schwarz.unknowns.size(); ++s) expected += schwarz.subdomain_solve(s, r);

  mobility::NearContactPreconditioner preconditioner(coupling_gap, target);
  preconditioner.update(a);
  // The subdomain factors are solved as 6×6 blocks (block_triangular_solve.hpp), so this
  // checks those solves too.
  EXPECT_EQ(preconditioner.block_solved_subdomains(), preconditioner.subdomains());
  Eigen::VectorXd z;
  preconditioner.apply(r, z);
  EXPECT_LE((z - expected).norm(), 1e-10 * expected.norm());
}

// The multiplicative sweep against its definition, computed here densely: z = 0, ρ = r; for
// each subdomain s in turn, δ = P_s⁻¹ R_s ρ, z += R_sᵀ δ, ρ −= P R_sᵀ δ (the full product
// with P, not the implementation's cut couplings), over the colours forward and then all of
// them backward (the implementation skips the last colour on the way back, which must add
// nothing). Within a colour the subdomains must touch disjoint sets of particles — their
// own and the P-neighbours of those — which is what makes the colour's solves independent
// of their order and of the thread that does them; checked here from P's pattern. The
// sweep is symmetric, so u·(B v) = v·(B u). Tolerance as for the additive sum: backward-
// stable SPD solves with κ(P_s) ≲ 1e5, 1e-10 relative.
TEST(NearContactPreconditioner, MultiplicativeSweepMatchesItsDefinition) {
  const double coupling_gap = 0.02;
  const int target = 5;  // small, so that some colours hold several subdomains
  const model::SuspensionModel m = assembled_test_system();
  const mobility::ResistanceMatrix& a = m.resistance();
  const int n = a.particles();
  const DenseSchwarz schwarz(a, coupling_gap, target);
  ASSERT_GT(schwarz.copies, static_cast<std::size_t>(n));

  mobility::NearContactPreconditioner preconditioner(coupling_gap, target, mobility::SchwarzSweep::multiplicative);
  preconditioner.update(a);
  const auto colours = preconditioner.sweep_colours();
  ASSERT_GE(colours.size(), 2u) << "the test needs neighbouring subdomains";
  ASSERT_TRUE(std::any_of(colours.begin(), colours.end(), [](const auto& c) { return c.size() >= 2; }))
      << "the test needs a colour of several subdomains, or the disjointness check means nothing";
  std::vector<int> sweep;
  for (const auto& colour : colours) sweep.insert(sweep.end(), colour.begin(), colour.end());
  std::vector<int> sorted = sweep;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(schwarz.unknowns.size());
  for (std::size_t s = 0; s < all.size(); ++s) all[s] = static_cast<int>(s);
  ASSERT_EQ(sorted, all) << "every subdomain once in the sweep";

  // Disjointness within a colour: the particles each subdomain reaches through P.
  const auto reached = [&](int s) {
    std::set<int> set;
    for (std::size_t u = 0; u < schwarz.unknowns[static_cast<std::size_t>(s)].size(); u += 6) {
      const int i = schwarz.unknowns[static_cast<std::size_t>(s)][u] / 6;
      for (int j = 0; j < n; ++j)
        if (schwarz.p.block<6, 6>(6 * j, 6 * i).cwiseAbs().maxCoeff() > 0.0) set.insert(j);
    }
    return set;
  };
  for (const auto& colour : colours)
    for (std::size_t x = 0; x < colour.size(); ++x)
      for (std::size_t y = x + 1; y < colour.size(); ++y) {
        const auto sx = reached(colour[x]), sy = reached(colour[y]);
        for (int i : sx) EXPECT_EQ(sy.count(i), 0u) << "subdomains " << colour[x] << " and " << colour[y];
      }

  const auto sweep_of = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(r.size()), rho = r;
    std::vector<int> order = sweep;
    order.insert(order.end(), sweep.rbegin(), sweep.rend());
    for (int s : order) {
      const Eigen::VectorXd delta = schwarz.subdomain_solve(static_cast<std::size_t>(s), rho);
      z += delta;
      rho -= schwarz.p * delta;
    }
    return z;
  };
  const Eigen::VectorXd r = random_vector(6 * n);
  const Eigen::VectorXd expected = sweep_of(r);
  Eigen::VectorXd z;
  preconditioner.apply(r, z);
  EXPECT_LE((z - expected).norm(), 1e-10 * expected.norm());

  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(6 * n, -1.0, 2.0).array().sin();
  Eigen::VectorXd bu;
  preconditioner.apply(u, bu);
  EXPECT_NEAR(u.dot(z), r.dot(bu), 1e-10 * std::abs(u.dot(z)));
}

// With a coupling gap below every gap no pair is coupled: the subdomains do not overlap, the
// blocks of diag(P_s) are the particles in subdomain order, and P⁻¹ must be block Jacobi,
// z_i = A_ii⁻¹ r_i, in particle order (a gather/scatter slip would permute it). 6×6 solves of
// blocks with κ ≲ 1e3: 1e-12.
TEST(NearContactPreconditioner, SubdomainsWithoutCouplingsAreBlockJacobiInParticleOrder) {
  const model::SuspensionModel m = assembled_test_system();
  const mobility::ResistanceMatrix& a = m.resistance();
  const int n = a.particles();
  const std::vector<int> core = mobility::grow_subdomains(n, a.pairs(), 20);
  ASSERT_GE(*std::max_element(core.begin(), core.end()), 2) << "the test needs several subdomains";
  for (std::size_t k = 0; k < a.pairs().size(); ++k) ASSERT_GT(a.pair_gap(k), 2e-7);  // so none is coupled
  const Eigen::VectorXd r = random_vector(6 * n);
  Eigen::VectorXd expected(6 * n);
  for (int i = 0; i < n; ++i)
    expected.segment<6>(6 * i) = a.diagonal_block(i).llt().solve(Eigen::Matrix<double, 6, 1>(r.segment<6>(6 * i)));
  mobility::NearContactPreconditioner preconditioner(1e-7, 20);
  preconditioner.update(a);
  Eigen::VectorXd z;
  preconditioner.apply(r, z);
  EXPECT_LE((z - expected).norm(), 1e-12 * expected.norm());
}

}  // namespace
}  // namespace lubdyn
