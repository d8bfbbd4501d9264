#include "near_contact_preconditioner.hpp"

#include <omp.h>

#include <algorithm>
#include <string>

#include "lubdyn/mobility/mobility_solver.hpp"
#include "lubdyn/mobility/subdomain_partition.hpp"
#include "lubdyn/mobility/threading.hpp"

namespace lubdyn::mobility {
namespace {

/// Pair k's off-diagonal block of A as lower_pair_block gives it (rows of particle j,
/// columns of particle i, i < j), or its transpose (rows of i, columns of j).
Mat6 pair_block(const ResistanceMatrix& a, std::size_t k, bool transposed) {
  const Mat6 lower = a.lower_pair_block(k);
  return transposed ? Mat6(lower.transpose()) : lower;
}

/// Whether work over `subdomains` subdomains is shared over the OpenMP threads. Not with one
/// subdomain or one thread: a parallel region around a single CHOLMOD factor only adds cost
/// (CHOLMOD's own OpenMP loops nested inside one made a step 1.9× slower; a team waiting on
/// one serial solve, 6% slower).
bool shared_over_threads(std::size_t subdomains) { return subdomains > 1 && available_threads() > 1; }

/// Run ok = body(s) for each subdomain s in `schedule` order, over the OpenMP threads (dynamic
/// schedule) when shared_over_threads; returns the highest s whose body failed, or −1.
template <class Body>
int for_each_subdomain(const std::vector<int>& schedule, Body body) {
  const int count = static_cast<int>(schedule.size());
  int failed = -1;
  if (!shared_over_threads(schedule.size())) {
    for (int s : schedule)
      if (!body(s)) failed = std::max(failed, s);
    return failed;
  }
#pragma omp parallel for schedule(dynamic, 1)
  for (int q = 0; q < count; ++q) {
    const int s = schedule[static_cast<std::size_t>(q)];
    if (!body(s)) {
#pragma omp critical(near_contact_failure)
      failed = std::max(failed, s);
    }
  }
  return failed;
}

}  // namespace

NearContactPreconditioner::NearContactPreconditioner(double coupling_gap, int subdomain_size, SchwarzSweep schwarz)
    : coupling_gap_(coupling_gap), subdomain_size_(subdomain_size), schwarz_(schwarz), solve_runs_(omp_get_max_threads()) {}

NearContactPreconditioner::~NearContactPreconditioner() { release(); }

NearContactPreconditioner::Subdomain::Subdomain() {
  cholmod_start(&common);
  // AMD only: METIS, CHOLMOD's other default try, gave no smaller factor here (66 against 68 ms
  // per solve at N = 4000, docs/performance.md) and costs more to run at each re-analysis.
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_AMD;
  common.final_ll = 1;
}

NearContactPreconditioner::Subdomain::~Subdomain() {
  if (factor) cholmod_free_factor(&factor, &common);
  if (p) cholmod_free_sparse(&p, &common);
  workspace.release(&common);
  cholmod_finish(&common);
}

void NearContactPreconditioner::release() {
  subdomains_.clear();
  schedule_.clear();
  sweep_.clear();
  colour_start_.clear();
}

bool NearContactPreconditioner::pattern_is_stale(const ResistanceMatrix& a) const {
  if (subdomains_.empty() || pattern_version_ != a.pattern_version()) return true;
  const std::size_t pairs = a.pairs().size();
  for (std::size_t k = 0; k < pairs; ++k)
    if (!in_pattern_[k] && a.pair_gap(k) < coupling_gap_) return true;
  return false;
}

void NearContactPreconditioner::build_subdomain_copies(const ResistanceMatrix& a) {
  const auto pairs = a.pairs();
  const int particles = a.particles();
  // Grown on the particles' own numbering, whatever A's (grow_subdomains depends on the
  // order it meets the particles in), so that A's numbering changes where the data sit and
  // not how the subdomains are cut.
  const std::span<const int> order = a.order();
  std::vector<geometry::NeighbourPair> particle_pairs(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const int p = order[static_cast<std::size_t>(pairs[k].i)], q = order[static_cast<std::size_t>(pairs[k].j)];
    particle_pairs[k] = {std::min(p, q), std::max(p, q)};
  }
  const std::vector<int> grown = grow_subdomains(particles, particle_pairs, subdomain_size_);
  std::vector<int> core(grown.size());
  for (std::size_t s = 0; s < core.size(); ++s) core[s] = grown[static_cast<std::size_t>(order[s])];
  const int count = particles > 0 ? *std::max_element(core.begin(), core.end()) + 1 : 0;
  // Each subdomain: its core particles plus every particle coupled to one of them, so that
  // every coupled pair lies whole inside at least one subdomain.
  std::vector<std::vector<int>> members(static_cast<std::size_t>(count));
  for (int p = 0; p < particles; ++p) members[static_cast<std::size_t>(core[static_cast<std::size_t>(p)])].push_back(p);
  for (std::size_t k : coupled_) {
    const int ci = core[static_cast<std::size_t>(pairs[k].i)], cj = core[static_cast<std::size_t>(pairs[k].j)];
    if (ci == cj) continue;
    members[static_cast<std::size_t>(ci)].push_back(pairs[k].j);
    members[static_cast<std::size_t>(cj)].push_back(pairs[k].i);
  }
  // Copies numbered subdomain after subdomain, each subdomain's in particle order.
  copy_particle_.clear();
  subdomains_.clear();
  std::vector<std::vector<std::pair<int, int>>> copies(static_cast<std::size_t>(particles));  // (subdomain, copy)
  for (int s = 0; s < count; ++s) {
    auto& list = members[static_cast<std::size_t>(s)];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    auto& sub = *subdomains_.emplace_back(std::make_unique<Subdomain>());
    sub.first_copy = static_cast<int>(copy_particle_.size());
    sub.copies = static_cast<int>(list.size());
    for (int p : list) {
      copies[static_cast<std::size_t>(p)].emplace_back(s, static_cast<int>(copy_particle_.size()));
      copy_particle_.push_back(p);
    }
  }
  identity_copies_ = count == 1 && copy_particle_.size() == static_cast<std::size_t>(particles);
  copy_rhs_.resize(6 * static_cast<Eigen::Index>(copy_particle_.size()));
  copy_solution_.resize(copy_rhs_.size());
  copies_start_.assign(static_cast<std::size_t>(particles) + 1, 0);
  copies_of_particle_.clear();
  for (int p = 0; p < particles; ++p) {
    for (const auto& [s, e] : copies[static_cast<std::size_t>(p)]) copies_of_particle_.push_back(e);
    copies_start_[static_cast<std::size_t>(p) + 1] = static_cast<int>(copies_of_particle_.size());
  }
  // The coupled pairs, once per subdomain that holds both particles, as pairs of local copies.
  for (std::size_t k : coupled_)
    for (const auto& [si, ei] : copies[static_cast<std::size_t>(pairs[k].i)])
      for (const auto& [sj, ej] : copies[static_cast<std::size_t>(pairs[k].j)])
        if (si == sj) {
          auto& sub = *subdomains_[static_cast<std::size_t>(si)];
          const int li = ei - sub.first_copy, lj = ej - sub.first_copy;
          sub.pairs.push_back({std::min(li, lj), std::max(li, lj), k, li > lj});
        }
  // The coupled pairs cut by a subdomain's boundary (one particle in it, the other not): the
  // multiplicative sweep carries a subdomain's correction to the residual of their partners.
  if (schwarz_ == SchwarzSweep::multiplicative && count > 1) {
    const auto holds = [&copies](int particle, int s) {
      const auto& list = copies[static_cast<std::size_t>(particle)];
      return std::any_of(list.begin(), list.end(), [s](const auto& c) { return c.first == s; });
    };
    // Each subdomain holding `inside` but not `outside` gets the cut; the block enters
    // transposed when the inside particle is the pair's j.
    const auto add_cuts = [&](std::size_t k, int inside, int outside, bool transposed) {
      for (const auto& [s, e] : copies[static_cast<std::size_t>(inside)])
        if (!holds(outside, s)) {
          auto& sub = *subdomains_[static_cast<std::size_t>(s)];
          sub.cuts.push_back({e - sub.first_copy, outside, k, transposed});
        }
    };
    for (std::size_t k : coupled_) {
      add_cuts(k, pairs[k].i, pairs[k].j, false);
      add_cuts(k, pairs[k].j, pairs[k].i, true);
    }
    colour_subdomains();
  }
  // Subdomain factors are simplicial: CHOLMOD makes a factor with enough fill (here from ~150
  // particles) supernodal, whose solve calls BLAS, and Debian's OpenBLAS (pthreads build)
  // serialises concurrent calls on a mutex (2.6× the time on two threads at N = 4000; simplicial
  // is faster on one thread too). One factor for the whole box stays supernodal (half the time
  // of simplicial, and no concurrent calls). Neither choice depends on the thread count.
  if (subdomains_.size() > 1)
    for (auto& sub : subdomains_) {
      sub->common.supernodal = CHOLMOD_SIMPLICIAL;
      sub->block_ordering = true;
    }
  // Largest first, so that the dynamic schedule ends with the small ones.
  schedule_.resize(subdomains_.size());
  for (std::size_t s = 0; s < schedule_.size(); ++s) schedule_[s] = static_cast<int>(s);
  std::stable_sort(schedule_.begin(), schedule_.end(), [this](int x, int y) {
    return subdomains_[static_cast<std::size_t>(x)]->copies > subdomains_[static_cast<std::size_t>(y)]->copies;
  });
  // Additive Schwarz: the subdomains by the mean block row of their copies, i.e. by slab
  // when A is numbered by slabs, so that each thread takes a run of neighbouring ones.
  std::vector<double> mean_row(subdomains_.size(), 0.0);
  for (std::size_t s = 0; s < subdomains_.size(); ++s) {
    const Subdomain& sub = *subdomains_[s];
    double sum = 0.0;
    for (int e = 0; e < sub.copies; ++e) sum += copy_particle_[static_cast<std::size_t>(sub.first_copy + e)];
    mean_row[s] = sub.copies > 0 ? sum / sub.copies : 0.0;
  }
  by_position_.resize(subdomains_.size());
  for (std::size_t s = 0; s < by_position_.size(); ++s) by_position_[s] = static_cast<int>(s);
  std::stable_sort(by_position_.begin(), by_position_.end(),
                   [&mean_row](int x, int y) { return mean_row[static_cast<std::size_t>(x)] < mean_row[static_cast<std::size_t>(y)]; });
}

void NearContactPreconditioner::colour_subdomains() {
  // Subdomains s and t conflict when they reach a common particle: one of their copies, or
  // the outside partner of one of their cut couplings (the particles whose residual a step of
  // the sweep reads or writes). Greedy colouring in index order: deterministic, and
  // subdomains grown one after another (neighbours in space) get different colours.
  const int count = static_cast<int>(subdomains_.size());
  const int particles = static_cast<int>(copies_start_.size()) - 1;
  std::vector<std::vector<int>> reaching(static_cast<std::size_t>(particles));
  for (int s = 0; s < count; ++s) {
    const Subdomain& sub = *subdomains_[static_cast<std::size_t>(s)];
    for (int e = 0; e < sub.copies; ++e)
      reaching[static_cast<std::size_t>(copy_particle_[static_cast<std::size_t>(sub.first_copy + e)])].push_back(s);
    for (const auto& cut : sub.cuts) reaching[static_cast<std::size_t>(cut.outside)].push_back(s);
  }
  std::vector<std::vector<int>> conflicts(static_cast<std::size_t>(count));
  for (auto& list : reaching) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int s : list)
      for (int t : list)
        if (s != t) conflicts[static_cast<std::size_t>(s)].push_back(t);
  }
  std::vector<int> colour(static_cast<std::size_t>(count), -1);
  int colours = 0;
  for (int s = 0; s < count; ++s) {
    std::vector<char> taken(static_cast<std::size_t>(colours) + 1, 0);
    for (int t : conflicts[static_cast<std::size_t>(s)])
      if (colour[static_cast<std::size_t>(t)] >= 0) taken[static_cast<std::size_t>(colour[static_cast<std::size_t>(t)])] = 1;
    int c = 0;
    while (taken[static_cast<std::size_t>(c)]) ++c;
    colour[static_cast<std::size_t>(s)] = c;
    colours = std::max(colours, c + 1);
  }
  sweep_.clear();
  colour_start_.assign(1, 0);
  for (int c = 0; c < colours; ++c) {
    for (int s = 0; s < count; ++s)
      if (colour[static_cast<std::size_t>(s)] == c) sweep_.push_back(s);
    colour_start_.push_back(static_cast<int>(sweep_.size()));
  }
  sweep_residual_.resize(6 * static_cast<Eigen::Index>(particles));
}

bool NearContactPreconditioner::Subdomain::analyse() {
  // Rows of column block e: the diagonal block, then the partner copies f > e in order.
  std::vector<std::vector<int>> partners(static_cast<std::size_t>(copies));
  for (const auto& cp : pairs) partners[static_cast<std::size_t>(cp.low)].push_back(cp.high);
  for (auto& list : partners) std::sort(list.begin(), list.end());
  for (auto& cp : pairs) {
    const auto& list = partners[static_cast<std::size_t>(cp.low)];
    cp.slot = static_cast<int>(std::lower_bound(list.begin(), list.end(), cp.high) - list.begin());
  }

  const std::size_t n = 6 * static_cast<std::size_t>(copies);
  const std::size_t nnz = 21 * static_cast<std::size_t>(copies) + 36 * pairs.size();
  p = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/1, /*packed=*/1, /*stype=*/-1, CHOLMOD_REAL, &common);
  if (!p) return false;
  int* colp = static_cast<int*>(p->p);
  int* rows = static_cast<int*>(p->i);
  int position = 0;
  for (int block = 0; block < copies; ++block)
    for (int c = 0; c < 6; ++c) {
      colp[6 * block + c] = position;
      for (int r = c; r < 6; ++r) rows[position++] = 6 * block + r;
      for (int j : partners[static_cast<std::size_t>(block)])
        for (int r = 0; r < 6; ++r) rows[position++] = 6 * j + r;
    }
  colp[n] = position;
  if (!block_ordering) {
    factor = cholmod_analyze(p, &common);
    return factor != nullptr;
  }
  // AMD on the graph of the copies (one node per 6×6 block), expanded to the scalar unknowns
  // and given to CHOLMOD without postordering, so that L is made of whole 6×6 blocks.
  cholmod_sparse* graph = cholmod_allocate_sparse(static_cast<size_t>(copies), static_cast<size_t>(copies),
                                                  static_cast<size_t>(copies) + pairs.size(), 1, 1, -1, CHOLMOD_PATTERN,
                                                  &common);
  if (!graph) return false;
  int* gp = static_cast<int*>(graph->p);
  int* gi = static_cast<int*>(graph->i);
  int entries = 0;
  for (int block = 0; block < copies; ++block) {
    gp[block] = entries;
    gi[entries++] = block;
    for (int j : partners[static_cast<std::size_t>(block)]) gi[entries++] = j;
  }
  gp[copies] = entries;
  std::vector<int> order(static_cast<std::size_t>(copies));
  const bool ordered = cholmod_amd(graph, nullptr, 0, order.data(), &common);
  cholmod_free_sparse(&graph, &common);
  if (!ordered) return false;
  const std::vector<int> permutation = block_permutation_for(order);
  common.nmethods = 1;
  common.method[0].ordering = CHOLMOD_GIVEN;
  common.postorder = 0;
  factor = cholmod_analyze_p(p, const_cast<int*>(permutation.data()), nullptr, 0, &common);
  block_work.resize(n);
  return factor != nullptr;
}

bool NearContactPreconditioner::Subdomain::solve(const double* b, double* x) noexcept {
  if (!blocks.empty()) {
    blocks.solve(b, x, block_work.data());
    return true;
  }
  return workspace.solve(factor, b, x, 6 * static_cast<Eigen::Index>(copies), &common);
}

void NearContactPreconditioner::build_pattern(const ResistanceMatrix& a) {
  release();
  const auto pairs = a.pairs();
  coupled_.clear();
  in_pattern_.assign(pairs.size(), 0);
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (a.pair_gap(k) < 2.0 * coupling_gap_) {
      coupled_.push_back(k);
      in_pattern_[k] = 1;
    }
  build_subdomain_copies(a);

  const int failed = for_each_subdomain(schedule_, [this](int s) { return subdomains_[static_cast<std::size_t>(s)]->analyse(); });
  if (failed >= 0) {
    const int status = subdomains_[static_cast<std::size_t>(failed)]->common.status;
    release();
    throw SolveError("near-contact preconditioner: cholmod_analyze failed (status " + std::to_string(status) + ")");
  }
  pattern_version_ = a.pattern_version();
}

void NearContactPreconditioner::Subdomain::fill_values(const ResistanceMatrix& a, const int* copy_particle) {
  const int* colp = static_cast<const int*>(p->p);
  double* values = static_cast<double*>(p->x);
  for (int e = 0; e < copies; ++e) {
    const Mat6 d = a.diagonal_block(copy_particle[first_copy + e]);
    for (int c = 0; c < 6; ++c)
      for (int r = c; r < 6; ++r) values[colp[6 * e + c] + (r - c)] = d(r, c);
  }
  for (const auto& cp : pairs) {
    // The copy of i may come after the copy of j, and then the block enters transposed.
    const Mat6 b = pair_block(a, cp.pair, cp.transposed);
    for (int col = 0; col < 6; ++col) {
      double* column = values + colp[6 * cp.low + col] + (6 - col) + 6 * cp.slot;
      for (int r = 0; r < 6; ++r) column[r] = b(r, col);
    }
  }
  for (auto& cut : cuts) cut.block = pair_block(a, cut.pair, cut.transposed);
}

bool NearContactPreconditioner::Subdomain::factorize() {
  if (!cholmod_factorize(p, factor, &common) || common.status == CHOLMOD_NOT_POSDEF) return false;
  // A factor whose blocks assign() cannot read (it then stays empty) is solved by CHOLMOD.
  if (block_ordering) blocks.assign(*factor);
  return true;
}

void NearContactPreconditioner::update(const ResistanceMatrix& a) {
  if (pattern_is_stale(a)) build_pattern(a);
  const int failed = for_each_subdomain(schedule_, [this, &a](int s) {
    Subdomain& sub = *subdomains_[static_cast<std::size_t>(s)];
    sub.fill_values(a, copy_particle_.data());
    return sub.factorize();
  });
  if (failed >= 0) {
    // The failing column as a particle: copy minor / 6 of that subdomain, a row of A.
    const Subdomain& sub = *subdomains_[static_cast<std::size_t>(failed)];
    const std::size_t copy = static_cast<std::size_t>(sub.first_copy) + sub.factor->minor / 6;
    const int particle = copy < copy_particle_.size() ? a.order()[static_cast<std::size_t>(copy_particle_[copy])] : -1;
    throw SolveError("near-contact preconditioner is not positive definite (particle " + std::to_string(particle) +
                     ", subdomain " + std::to_string(failed) + ")");
  }
}

void NearContactPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  z.resize(r.size());
  clear_failure();
  if (shares_over_threads()) {
#pragma omp parallel
    apply_in_team(r, z);
  } else {
    apply_in_team(r, z);
  }
  throw_if_failed();
}

int NearContactPreconditioner::block_solved_subdomains() const {
  return static_cast<int>(std::count_if(subdomains_.begin(), subdomains_.end(), [](const auto& s) { return !s->blocks.empty(); }));
}

std::vector<std::vector<int>> NearContactPreconditioner::sweep_colours() const {
  std::vector<std::vector<int>> colours;
  for (std::size_t c = 0; c + 1 < colour_start_.size(); ++c)
    colours.emplace_back(sweep_.begin() + colour_start_[c], sweep_.begin() + colour_start_[c + 1]);
  return colours;
}

bool NearContactPreconditioner::shares_over_threads() const {
  if (!shared_over_threads(subdomains_.size())) return false;
  if (schwarz_ == SchwarzSweep::additive || identity_copies_) return true;
  // The sweep is shared only when its colours hold two subdomains or more on average: with
  // fewer (e.g. nine subdomains at N = 859, nearly all touching) it is nearly serial and a
  // team only waits at its barriers, slower than one thread.
  const std::size_t colours = colour_start_.size() - 1;
  return subdomains_.size() >= 2 * colours;
}

void NearContactPreconditioner::throw_if_failed() const {
  if (failed_subdomain_ >= 0)
    throw SolveError("near-contact preconditioner: cholmod_solve2 failed (status " +
                     std::to_string(subdomains_[static_cast<std::size_t>(failed_subdomain_)]->common.status) +
                     ", subdomain " + std::to_string(failed_subdomain_) + ")");
}

bool NearContactPreconditioner::apply_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  if (identity_copies_) {  // one subdomain: P's blocks are the particles
#pragma omp single
    {
      Subdomain& sub = *subdomains_.front();
      if (!sub.workspace.solve(sub.factor, r.data(), z.data(), r.size(), &sub.common)) failed_subdomain_ = 0;
    }
    return failed_subdomain_ < 0;
  }
  if (schwarz_ == SchwarzSweep::multiplicative) return apply_multiplicative_in_team(r, z);
  // Additive Schwarz: z = Σ_s R_sᵀ P_s⁻¹ R_s r, the subdomains shared out over the threads.
  const bool solved = solve_subdomains_in_team(r);
  const int particles = static_cast<int>(copies_start_.size()) - 1;
#pragma omp for schedule(static)
  for (int p = 0; p < particles; ++p) sum_copies(p, p + 1, z.data());
  return solved;
}

bool NearContactPreconditioner::solve_subdomains_in_team(const Eigen::VectorXd& r) {
  // Each thread first one contiguous run of by_position_ (⌈count / threads⌉ each, as an `omp
  // for`'s static schedule): with A numbered by slabs, the subdomains of its own slab, whose r
  // it reads and whose copies it sums in the loop after, mostly in its own cache. Then, done
  // with its own, what is left of its neighbours' runs (team_work_ranges.hpp), from the ends
  // nearest its slab. All closed by a TeamBarrier instead of an `omp for`'s (team_barrier.hpp).
  // On two threads this took 0.97–0.99× the time of the static runs alone, which themselves
  // beat a dynamic schedule. Who solves a subdomain does not change the bits.
  const int count = static_cast<int>(by_position_.size());
  const int team = omp_get_num_threads(), thread = omp_get_thread_num();
  const int per_thread = (count + team - 1) / team;
  const int first = std::min(count, per_thread * thread), last = std::min(count, per_thread * (thread + 1));
  const auto solve = [this, &r](int q) {
    const int s = by_position_[static_cast<std::size_t>(q)];
    Subdomain& sub = *subdomains_[static_cast<std::size_t>(s)];
    const Eigen::Index offset = 6 * static_cast<Eigen::Index>(sub.first_copy);
    // R_s r gathered by the thread that solves it, into its own cache (no barrier of its own).
    double* rhs = copy_rhs_.data() + offset;
    const int* particle = copy_particle_.data() + sub.first_copy;
    for (int e = 0; e < sub.copies; ++e) Eigen::Map<Vec6>(rhs + 6 * e) = r.segment<6>(6 * particle[e]);
    if (!sub.solve(rhs, copy_solution_.data() + offset)) {
#pragma omp critical(near_contact_failure)
      failed_subdomain_ = std::max(failed_subdomain_, s);
    }
  };
  solve_runs_.run(first, last, team, thread, solve);
  solve_barrier_.wait(team);
  return failed_subdomain_ < 0;
}

void NearContactPreconditioner::sum_copies(int first_row, int last_row, double* z) const {
  // Each row sums its copies in ascending copy order: the same sum whatever the threads.
  for (int p = first_row; p < last_row; ++p) {
    Vec6 sum = Vec6::Zero();
    for (int k = copies_start_[static_cast<std::size_t>(p)]; k < copies_start_[static_cast<std::size_t>(p) + 1]; ++k)
      sum += copy_solution_.segment<6>(6 * copies_of_particle_[static_cast<std::size_t>(k)]);
    Eigen::Map<Vec6>(z + 6 * p) = sum;
  }
}

bool NearContactPreconditioner::apply_multiplicative_in_team(const Eigen::VectorXd& r, Eigen::VectorXd& z) {
  // Symmetric multiplicative Schwarz: the colours forward, then back. The last colour is not
  // repeated: its steps left ρ = 0 on their own particles, so they would add nothing.
  const int particles = static_cast<int>(copies_start_.size()) - 1;
#pragma omp for schedule(static)
  for (int p = 0; p < particles; ++p) {
    sweep_residual_.segment<6>(6 * p) = r.segment<6>(6 * p);
    z.segment<6>(6 * p).setZero();
  }
  const int colours = static_cast<int>(colour_start_.size()) - 1;
  for (int pass = 0; pass < 2 * colours - 1; ++pass) {
    const int c = pass < colours ? pass : 2 * colours - 2 - pass;
#pragma omp for schedule(dynamic, 1)
    for (int q = colour_start_[static_cast<std::size_t>(c)]; q < colour_start_[static_cast<std::size_t>(c) + 1]; ++q)
      solve_on_residual(sweep_[static_cast<std::size_t>(q)], z);
  }
  return failed_subdomain_ < 0;
}

void NearContactPreconditioner::solve_on_residual(int s, Eigen::VectorXd& z) {
  Subdomain& sub = *subdomains_[static_cast<std::size_t>(s)];
  const Eigen::Index offset = 6 * static_cast<Eigen::Index>(sub.first_copy);
  double* rhs = copy_rhs_.data() + offset;
  const double* solution = copy_solution_.data() + offset;
  const int* particle = copy_particle_.data() + sub.first_copy;
  for (int e = 0; e < sub.copies; ++e) Eigen::Map<Vec6>(rhs + 6 * e) = sweep_residual_.segment<6>(6 * particle[e]);
  if (!sub.solve(rhs, copy_solution_.data() + offset)) {
#pragma omp critical(near_contact_failure)
    failed_subdomain_ = std::max(failed_subdomain_, s);
    return;
  }
  // ρ ← ρ − P R_sᵀ δ: on the subdomain's own particles P_s δ = R_s ρ, so ρ there becomes 0.
  for (int e = 0; e < sub.copies; ++e) {
    z.segment<6>(6 * particle[e]) += Eigen::Map<const Vec6>(solution + 6 * e);
    sweep_residual_.segment<6>(6 * particle[e]).setZero();
  }
  for (const auto& cut : sub.cuts)
    sweep_residual_.segment<6>(6 * cut.outside).noalias() -= cut.block * Eigen::Map<const Vec6>(solution + 6 * cut.copy);
}

}  // namespace lubdyn::mobility
