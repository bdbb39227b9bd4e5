/**
 * @file stable_hash.h
 * @brief A stable 64-bit hash over exact bytes (FNV-1a, finalised with
 *        splitmix64) and a counter-based normal sampler built on it.
 *
 *        std::hash is implementation-defined and may change between standard
 *        libraries or runs; the belief-PRM needs a hash that gives the same
 *        value in every process, because the seed of its simulated future
 *        observations is derived from the inputs of a query (so the same query
 *        always yields the same answer, across processes and ROS transports).
 */
#ifndef MPTP_COMMON_STABLE_HASH_H
#define MPTP_COMMON_STABLE_HASH_H

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace mptp {

/// @brief splitmix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mix.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// @brief FNV-1a over the exact bytes fed in; value() applies splitmix64.
class StableHasher {
 public:
  StableHasher& bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001b3ULL;
    }
    return *this;
  }
  StableHasher& u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));  // little-endian, any host
    return bytes(b, 8);
  }
  StableHasher& i64(std::int64_t v) { return u64(static_cast<std::uint64_t>(v)); }
  /// The exact bit pattern of a double (0.0 and -0.0 differ; so do NaN payloads).
  StableHasher& f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return u64(bits);
  }
  /// Length-prefixed, so ("ab","c") and ("a","bc") differ.
  StableHasher& str(const std::string& s) {
    u64(s.size());
    return bytes(s.data(), s.size());
  }
  template <typename Derived>
  StableHasher& matrix(const Eigen::MatrixBase<Derived>& m) {
    for (Eigen::Index r = 0; r < m.rows(); ++r)
      for (Eigen::Index c = 0; c < m.cols(); ++c) f64(m(r, c));
    return *this;
  }
  std::uint64_t value() const { return splitmix64(h_); }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit offset basis
};

/// @brief Two independent standard normal samples determined by `key` alone
///        (Box-Muller on two 53-bit uniforms drawn from splitmix64(key),
///        splitmix64(key + 1)): no generator state, same value in any process.
inline Eigen::Vector2d keyedStandardNormal2(std::uint64_t key) {
  constexpr double kInv53 = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(splitmix64(key) >> 11) + 1.0) * kInv53;  // (0, 1]
  const double u2 = static_cast<double>(splitmix64(key ^ 0xd1b54a32d192ed03ULL) >> 11) * kInv53;  // [0, 1)
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * 3.14159265358979323846 * u2;
  return Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
}

}  // namespace mptp

#endif  // MPTP_COMMON_STABLE_HASH_H
