#include "mptp/motion/motion_context.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mptp/common/stable_hash.h"

namespace mptp {
namespace motion {

Status splitRoadmapEdits(const std::set<task::RoadmapEdit>& edits, std::set<std::string>* doors,
                         std::set<BlockedDisc>* blocked) {
  doors->clear();
  blocked->clear();
  for (const auto& e : edits) {
    if (e.kind == task::RoadmapEdit::Kind::kOpenDoor) {
      if (e.door.empty()) return Status::inputError("roadmap edit: an opened door without a name");
      doors->insert(e.door);
      continue;
    }
    const BlockedDisc& d = e.disc;
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.radius) || !(d.radius > 0))
      return Status::inputError("roadmap edit '" + formatBlockedEdit(d) +
                                "': a blocked disc needs a finite centre and a finite radius > 0 m");
    blocked->insert(d);
  }
  return Status::ok();
}

std::set<task::RoadmapEdit> joinRoadmapEdits(const std::set<std::string>& doors,
                                             const std::set<BlockedDisc>& blocked) {
  std::set<task::RoadmapEdit> out;
  for (const auto& d : doors) out.insert(task::RoadmapEdit::openDoor(d));
  for (const auto& d : blocked) out.insert(task::RoadmapEdit::blocked(d));
  return out;
}

bool MotionContext::operator==(const MotionContext& o) const {
  return node == o.node && std::memcmp(belief.mean.data(), o.belief.mean.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(belief.cov.data(), o.belief.cov.data(), 9 * sizeof(double)) == 0 && open_doors == o.open_doors &&
         blocked == o.blocked;
}

std::uint64_t MotionContext::hash() const {
  StableHasher h;
  h.i64(node).matrix(belief.mean).matrix(belief.cov).u64(open_doors.size());
  for (const auto& d : open_doors) h.str(d);
  // Appended only when present, so contexts without blocks hash as before.
  if (!blocked.empty()) {
    h.str(kBlockedEditPrefix).u64(blocked.size());
    for (const auto& b : blocked) h.f64(b.x).f64(b.y).f64(b.radius);
  }
  return h.value();
}

}  // namespace motion
}  // namespace mptp
