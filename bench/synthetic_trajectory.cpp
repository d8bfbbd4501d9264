// Writes a synthetic H5MD trajectory the size of a production run — N = 859, 1001 frames
// (100 strain units sampled every 0.1), Gaussian random walks with D = 0.05 plus random
// velocities — for timing `lubdyn analyze`:
//   build/bench/lubdyn_synthetic_trajectory out/synthetic.h5
//   /usr/bin/time -v build/src/lubdyn analyze out/synthetic.h5 --out out/synthetic_analysis
#include <cstdio>
#include <random>

#include "synthetic_h5md.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.h5\n", argv[0]);
    return 2;
  }
  lubdyn::testing::SyntheticTrajectory t;
  t.particles = 859;
  t.dt = 0.1;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, t.box);
  std::vector<double> x(3 * t.particles);
  for (auto& v : x) v = u(rng);
  for (int f = 0; f < 1001; ++f) {
    t.positions.insert(t.positions.end(), x.begin(), x.end());
    for (auto& v : x) v += 0.1 * g(rng);  // 2 D Δ = 0.01: D = 0.05
    for (int i = 0; i < 3 * t.particles; ++i) t.velocities.push_back(g(rng));
  }
  lubdyn::testing::write_synthetic_h5md(argv[1], t);
  std::printf("wrote %s: N = %d, %zu frames\n", argv[1], t.particles, t.frames());
  return 0;
}
