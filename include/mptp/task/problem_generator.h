/**
 * @file problem_generator.h
 * @brief Generates the shipped PDDL problems and `table` cost files from the
 *        world YAMLs (config/worlds/{office,corridor,willow}.yaml), so that
 *        rooms, doors, connectivity and costs come from one source.
 *
 * Written (paths relative to the source directory):
 *  - pddl/office/problems/office_c3_c4_c6_c9.pddl (the paper's scenario) and
 *    office_c2.pddl, office_c4.pddl, office_c6.pddl (c cubicles, see kOfficeSubsets);
 *  - pddl/corridor/problems/corridor_r2_r3.pddl (visit r2 and r3 from r1) and
 *    corridor_rooms_<n>.pddl, n = 1..9 (visit the first n rooms after the start);
 *  - pddl/willow/problems/willow_k<k>.pddl, k = 2, 3, 4;
 *  - pddl/<domain>/tables/<world>.yaml: `table` costs. Office and willow:
 *    distance between region centres. Corridor: room -> room through the
 *    corridor = centre -> own door -> other door -> centre (straight
 *    segments between door centres); room <-> automatic door = centre to door
 *    centre.
 */
#ifndef MPTP_TASK_PROBLEM_GENERATOR_H
#define MPTP_TASK_PROBLEM_GENERATOR_H

#include <string>
#include <vector>

#include "mptp/common/status.h"

#include "mptp/world/world.h"

namespace mptp {
namespace task {

struct GeneratedFile {
  std::string path;     ///< relative to the source directory
  std::string content;
};

/// @brief A problem asked for by goal regions (the ROS plan service's request).
struct ProblemRequest {
  /// office: the cubicles to collect from (then deliver through the lift);
  /// corridor: the rooms to visit.
  std::vector<std::string> goal_regions;
  std::string start_region;           ///< "" = the world's start region
  std::vector<std::string> achieved;  ///< facts already achieved: "(collected c3)", "(visited r2)"
};

/// @brief The problem text for `request` in the world's own domain (the
///        world's name: office or corridor). Unknown regions are kNotFound
///        errors that list the known ones.
Result<std::string> makeProblem(const world::World& world, const std::string& world_file,
                                const ProblemRequest& request);

/// @brief Generates every problem and table file from the worlds under `source_dir`.
Result<std::vector<GeneratedFile>> generateProblemFiles(const std::string& source_dir);

}  // namespace task
}  // namespace mptp

#endif  // MPTP_TASK_PROBLEM_GENERATOR_H
