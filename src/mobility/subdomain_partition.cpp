#include "lubdyn/mobility/subdomain_partition.hpp"

#include <algorithm>
#include <cstddef>
#include <map>

namespace lubdyn::mobility {

std::vector<int> grow_subdomains(int particles, std::span<const geometry::NeighbourPair> pairs,
                                 int target_size) {
  std::vector<int> domain(static_cast<std::size_t>(particles), 0);
  if (target_size <= 0 || target_size >= particles) return domain;
  // The partners of each particle, in the order of its pairs.
  const geometry::PairsByParticle by = geometry::pairs_by_particle(particles, pairs);
  std::vector<int> partner(by.pair.size());
  for (int v = 0; v < particles; ++v)
    for (int q = by.start[static_cast<std::size_t>(v)]; q < by.start[static_cast<std::size_t>(v) + 1]; ++q) {
      const auto& pr = pairs[by.pair[static_cast<std::size_t>(q)]];
      partner[static_cast<std::size_t>(q)] = pr.i == v ? pr.j : pr.i;
    }
  const auto neighbours = [&by, &partner](int v) {
    const auto first = static_cast<std::size_t>(by.start[static_cast<std::size_t>(v)]);
    return std::span<const int>(partner).subspan(first, static_cast<std::size_t>(by.start[static_cast<std::size_t>(v) + 1]) - first);
  };

  std::fill(domain.begin(), domain.end(), -1);
  std::vector<int> candidates;  // unassigned neighbours of grown subdomains: the next seeds
  std::size_t next_candidate = 0;
  int lowest_unassigned = 0;
  std::vector<int> members;
  std::vector<int> sizes;
  for (int count = 0; count < particles;) {
    int seed = -1;
    while (next_candidate < candidates.size() && seed < 0) {
      const int c = candidates[next_candidate++];
      if (domain[static_cast<std::size_t>(c)] < 0) seed = c;
    }
    if (seed < 0) {
      while (domain[static_cast<std::size_t>(lowest_unassigned)] >= 0) ++lowest_unassigned;
      seed = lowest_unassigned;
    }
    const int id = static_cast<int>(sizes.size());
    members.assign(1, seed);
    domain[static_cast<std::size_t>(seed)] = id;
    for (std::size_t head = 0; head < members.size() && static_cast<int>(members.size()) < target_size; ++head)
      for (int v : neighbours(members[head])) {
        if (domain[static_cast<std::size_t>(v)] >= 0) continue;
        domain[static_cast<std::size_t>(v)] = id;
        members.push_back(v);
        if (static_cast<int>(members.size()) == target_size) break;
      }
    for (int u : members)
      for (int v : neighbours(u))
        if (domain[static_cast<std::size_t>(v)] < 0) candidates.push_back(v);
    sizes.push_back(static_cast<int>(members.size()));
    count += static_cast<int>(members.size());
  }

  // Fold fragments into the neighbouring subdomain they share most pairs with, then renumber.
  const int smallest = std::max(1, target_size / 4);
  std::vector<int> target(sizes.size());
  for (std::size_t d = 0; d < sizes.size(); ++d) target[d] = static_cast<int>(d);
  std::vector<std::vector<int>> members_of(sizes.size());
  for (int v = 0; v < particles; ++v) members_of[static_cast<std::size_t>(domain[static_cast<std::size_t>(v)])].push_back(v);
  for (std::size_t d = 0; d < sizes.size(); ++d) {
    if (sizes[d] >= smallest) continue;
    std::map<int, int> shared;  // resolved neighbouring subdomain → pairs to it
    for (int u : members_of[d])
      for (int v : neighbours(u)) {
        int e = domain[static_cast<std::size_t>(v)];
        while (target[static_cast<std::size_t>(e)] != e) e = target[static_cast<std::size_t>(e)];
        if (e != static_cast<int>(d)) ++shared[e];
      }
    int best = -1, best_count = 0;
    for (const auto& [e, n] : shared)
      if (n > best_count) best = e, best_count = n;
    if (best >= 0) {
      target[d] = best;
      sizes[static_cast<std::size_t>(best)] += sizes[d];
    }
  }
  std::vector<int> number(sizes.size(), -1);
  int next = 0;
  for (int& d : domain) {
    int e = d;
    while (target[static_cast<std::size_t>(e)] != e) e = target[static_cast<std::size_t>(e)];
    if (number[static_cast<std::size_t>(e)] < 0) number[static_cast<std::size_t>(e)] = next++;
    d = number[static_cast<std::size_t>(e)];
  }
  return domain;
}

}  // namespace lubdyn::mobility
