#include "mptp/sim/tag_family.h"

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>

namespace mptp {
namespace sim {

std::shared_ptr<apriltag_family> makeTag36h11Family() {
  return std::shared_ptr<apriltag_family>(tag36h11_create(),
                                          [](apriltag_family* f) { tag36h11_destroy(f); });
}

int familySize(const apriltag_family& family) { return static_cast<int>(family.ncodes); }

}  // namespace sim
}  // namespace mptp
