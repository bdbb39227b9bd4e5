/**
 * @file roadmap_edit.h
 * @brief Roadmap edits as typed values: an automatic door opened, or a disc
 *        on the map that every motion must keep clear of (another robot parked
 *        on the way). A task::GeometricContext holds them typed; their text
 *        form (the door's name, "blocked:X,Y,R") is what messages, the command
 *        line and logs carry, and these are its one parser and formatter.
 */
#ifndef MPTP_TASK_ROADMAP_EDIT_H
#define MPTP_TASK_ROADMAP_EDIT_H

#include <string>

#include "mptp/common/status.h"

namespace mptp {
namespace task {

/**
 * @brief A disc on the map that roadmap paths must keep clear of, e.g. another
 *        robot parked on the way (recorded by the executor when a step timed
 *        out behind it). As a roadmap edit it is the string "blocked:X,Y,R":
 *        centre (X, Y) and radius R in metres, map frame, e.g.
 *        "blocked:1.5,4.9,0.35" (parseBlockedEdit, formatBlockedEdit).
 */
struct BlockedDisc {
  double x = 0.0;       ///< centre [m], map frame
  double y = 0.0;       ///< centre [m], map frame
  double radius = 0.0;  ///< [m], > 0: the obstacle's own extent

  bool operator==(const BlockedDisc& o) const { return x == o.x && y == o.y && radius == o.radius; }
  bool operator<(const BlockedDisc& o) const {
    if (x != o.x) return x < o.x;
    if (y != o.y) return y < o.y;
    return radius < o.radius;
  }
};

/// @brief The prefix of a blocked-disc roadmap edit ("blocked:").
extern const char* const kBlockedEditPrefix;
/// @brief True if `edit` starts with "blocked:" (a disc, not a door name).
bool isBlockedEdit(const std::string& edit);
/**
 * @brief Parses "blocked:X,Y,R" (three finite decimal numbers, no spaces
 *        needed, R > 0). kInputError naming the edit, the field and why.
 */
Result<BlockedDisc> parseBlockedEdit(const std::string& edit);
/// @brief "blocked:X,Y,R" with the shortest decimal forms that parse back to
///        the same doubles (so a context survives a round trip bit-identically).
std::string formatBlockedEdit(const BlockedDisc& disc);

/// @brief One roadmap edit in force from a plan's start.
struct RoadmapEdit {
  enum class Kind { kOpenDoor, kBlockedDisc };
  Kind kind = Kind::kBlockedDisc;
  std::string door;  ///< kOpenDoor: the automatic door's name
  BlockedDisc disc;  ///< kBlockedDisc

  static RoadmapEdit openDoor(std::string name);
  static RoadmapEdit blocked(const BlockedDisc& d);
  /// @brief The context form: the door's name, or formatBlockedEdit(disc).
  std::string toString() const;
  bool operator==(const RoadmapEdit& o) const { return kind == o.kind && door == o.door && disc == o.disc; }
  bool operator!=(const RoadmapEdit& o) const { return !(*this == o); }
  /// @brief Doors before discs; doors by name, discs by (x, y, radius).
  bool operator<(const RoadmapEdit& o) const {
    if (kind != o.kind) return kind < o.kind;
    if (door != o.door) return door < o.door;
    return disc < o.disc;
  }
};

/// @brief "blocked:X,Y,R" is a disc (parsed, errors as parseBlockedEdit); any
///        other non-empty text a door name (checked against a world by the
///        caller). kInputError for an empty edit.
Result<RoadmapEdit> parseRoadmapEdit(const std::string& text);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_ROADMAP_EDIT_H
