/**
 * @file resource_path.h
 * @brief Where the package's own files (config/, pddl/, maps/, urdf/) are, so
 *        that a path written relative to the package ("config/belief.yaml")
 *        resolves the same from the source tree, a devel space or an install
 *        space. No path is compiled in: the directory is the one given
 *        explicitly (setPackageDirectory, e.g. by a ROS node from
 *        ros::package::getPath), else found from the environment.
 */
#ifndef MPTP_COMMON_RESOURCE_PATH_H
#define MPTP_COMMON_RESOURCE_PATH_H

#include <string>

namespace mptp {

/**
 * @brief The package directory, the first of:
 *  1. the one given to setPackageDirectory();
 *  2. $MPTP_PACKAGE_DIR;
 *  3. the first entry of $ROS_PACKAGE_PATH that is the mptp package (holds
 *     its package.xml), or holds it as mptp/ (an install space's share/);
 *  4. beside the running executable: <prefix>/share/mptp of an install space
 *     (<prefix>/lib/mptp/<tool>), or the source directory that a devel space's
 *     .catkin file names (<devel>/lib/mptp/<tool>).
 * "" if none is found.
 */
std::string packageDirectory();

/// @brief Sets the package directory explicitly ("" = find it again).
void setPackageDirectory(const std::string& dir);

/// @brief `path` if absolute or empty, else packageDirectory()/path (and
///        `path` unchanged when no package directory is found).
std::string resolveResource(const std::string& path);

}  // namespace mptp

#endif  // MPTP_COMMON_RESOURCE_PATH_H
