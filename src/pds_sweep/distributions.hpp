// Monte Carlo dispersions drawn from a counter-based stream: sample i's values depend only on
// (seed, i), never on how many samples there are, which thread or MPI rank draws them, or on the
// standard library's distribution classes (whose algorithms are unspecified): std::mt19937_64 is
// fully specified, the transforms to normal and uniform are our own.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace pds::sweep {

// One step of SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", 2014).
std::uint64_t splitmix64(std::uint64_t& state);

// The random stream of one sample.
class SampleStream {
 public:
  SampleStream(std::uint64_t seed, std::uint64_t sample_index);
  double uniformOpen01();  // in (0, 1), 53 random bits
  double standardNormal();  // Box-Muller (Box & Muller 1958), cosine branch only

 private:
  std::mt19937_64 gen_;
};

struct Distribution {
  enum class Kind { kNormal, kUniform, kLognormal } kind = Kind::kNormal;
  // normal: a = mean, b = sigma; uniform: a = low, b = high; lognormal: a = mu, b = sigma of ln(x).
  double a = 0.0, b = 1.0;
  double sample(SampleStream& s) const;
  std::string describe() const;  // e.g. "normal(mean 2.5, sigma 5)"
};

}  // namespace pds::sweep
