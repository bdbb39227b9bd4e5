/**
 * @file tag_family.h
 * @brief Shared ownership of libapriltag's tag36h11 family, used both to draw
 *        tag textures (TagRenderer) and to decode them (TagDetector).
 */
#ifndef MPTP_SIM_TAG_FAMILY_H
#define MPTP_SIM_TAG_FAMILY_H

#include <memory>

extern "C" {
struct apriltag_family;
}

namespace mptp {
namespace sim {

/// @brief The tag36h11 family, destroyed with its last owner.
std::shared_ptr<apriltag_family> makeTag36h11Family();

/// @brief Number of distinct tag ids in a family (587 for tag36h11).
int familySize(const apriltag_family& family);

}  // namespace sim
}  // namespace mptp

#endif  // MPTP_SIM_TAG_FAMILY_H
