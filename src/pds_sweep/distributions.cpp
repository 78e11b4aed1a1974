#include "pds_sweep/distributions.hpp"

#include <cmath>
#include <sstream>

namespace pds::sweep {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t s = seed;
  const std::uint64_t a = splitmix64(s);
  std::uint64_t t = a ^ index;
  return splitmix64(t);
}
}  // namespace

SampleStream::SampleStream(std::uint64_t seed, std::uint64_t sample_index) : gen_(streamSeed(seed, sample_index)) {}

double SampleStream::uniformOpen01() {
  return (static_cast<double>(gen_() >> 11) + 0.5) * 0x1.0p-53;
}

double SampleStream::standardNormal() {
  const double u1 = uniformOpen01();
  const double u2 = uniformOpen01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);  // Box & Muller (1958)
}

double Distribution::sample(SampleStream& s) const {
  switch (kind) {
    case Kind::kNormal:
      return a + b * s.standardNormal();
    case Kind::kUniform:
      return a + (b - a) * s.uniformOpen01();
    case Kind::kLognormal:
      return std::exp(a + b * s.standardNormal());
  }
  return a;
}

std::string Distribution::describe() const {
  std::ostringstream o;
  o.precision(10);
  switch (kind) {
    case Kind::kNormal: o << "normal(mean " << a << ", sigma " << b << ")"; break;
    case Kind::kUniform: o << "uniform(low " << a << ", high " << b << ")"; break;
    case Kind::kLognormal: o << "lognormal(mu " << a << ", sigma " << b << ")"; break;
  }
  return o.str();
}

}  // namespace pds::sweep
