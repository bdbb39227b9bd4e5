#include "mptp/motion/motion_context.h"

#include <cstring>

#include "mptp/motion/stable_hash.h"

namespace mptp {
namespace motion {

bool MotionContext::operator==(const MotionContext& o) const {
  return node == o.node && std::memcmp(belief.mean.data(), o.belief.mean.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(belief.cov.data(), o.belief.cov.data(), 9 * sizeof(double)) == 0 && open_doors == o.open_doors;
}

std::uint64_t MotionContext::hash() const {
  StableHasher h;
  h.i64(node).matrix(belief.mean).matrix(belief.cov).u64(open_doors.size());
  for (const auto& d : open_doors) h.str(d);
  return h.value();
}

}  // namespace motion
}  // namespace mptp
