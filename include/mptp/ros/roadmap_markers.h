/**
 * @file roadmap_markers.h
 * @brief The belief-PRM's roadmap as rviz markers: nodes (points, coloured by
 *        kind) and edges (a line list).
 */
#ifndef MPTP_ROS_ROADMAP_MARKERS_H
#define MPTP_ROS_ROADMAP_MARKERS_H

#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "mptp/motion/roadmap.h"
#include "mptp/task/semantic_attachment.h"

namespace mptp {
namespace ros_adapter {

visualization_msgs::MarkerArray roadmapMarkers(const motion::Roadmap& roadmap, const std::string& frame_id);
/// @brief The roadmap of a belief_prm attachment; empty for other attachments.
visualization_msgs::MarkerArray roadmapMarkers(const task::SemanticAttachment& attachment, const std::string& frame_id);

}  // namespace ros_adapter
}  // namespace mptp

#endif  // MPTP_ROS_ROADMAP_MARKERS_H
