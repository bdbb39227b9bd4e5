/**
 * @file byte_reader.h
 * @brief Structured values out of a fuzz input's bytes, for targets whose
 *        input is not a file format (plan_request_fuzz.cpp). Each call takes
 *        bytes from the front; an exhausted input yields zeros, so every
 *        input decodes to some value and libFuzzer's mutations of a byte
 *        change one decision.
 */
#ifndef MPTP_TEST_FUZZ_BYTE_READER_H
#define MPTP_TEST_FUZZ_BYTE_READER_H

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace mptp {
namespace fuzz {

class ByteReader {
 public:
  ByteReader(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool boolean() { return (byte() & 1u) != 0; }

  /// @brief An integer in [lo, hi] (lo <= hi), from as few bytes as the range needs.
  template <typename T>
  T integer(T lo, T hi) {
    const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo);
    uint64_t v = 0;
    for (uint64_t covered = 0; covered < span && pos_ < size_; covered = (covered << 8) | 0xffu) v = (v << 8) | byte();
    if (span != std::numeric_limits<uint64_t>::max()) v %= span + 1;
    return static_cast<T>(static_cast<uint64_t>(lo) + v);
  }

  /// @brief A double in [lo, hi], from 4 bytes.
  double number(double lo, double hi) {
    const double u = static_cast<double>(integer<uint32_t>(0, std::numeric_limits<uint32_t>::max())) /
                     static_cast<double>(std::numeric_limits<uint32_t>::max());
    return lo + u * (hi - lo);
  }

  /// @brief Any double, NaN and infinities included: 8 raw bytes.
  double anyBits() {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  /// @brief A string of at most `max_length` bytes: up to the next "\\" not
  ///        followed by another "\\" (which stands for one backslash), or
  ///        the end of the input.
  std::string text(size_t max_length) {
    std::string s;
    while (s.size() < max_length && pos_ < size_) {
      const char c = static_cast<char>(data_[pos_++]);
      if (c == '\\') {
        if (pos_ < size_ && data_[pos_] == '\\') {
          ++pos_;
        } else {
          break;
        }
      }
      s.push_back(c);
    }
    return s;
  }

 private:
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace fuzz
}  // namespace mptp

#endif  // MPTP_TEST_FUZZ_BYTE_READER_H
