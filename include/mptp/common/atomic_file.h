/**
 * @file atomic_file.h
 * @brief Writing a state file so that a crash mid-write leaves the previous
 *        version: the text goes to `path`.tmp (its folder created), which is
 *        then renamed over `path`.
 */
#ifndef MPTP_COMMON_ATOMIC_FILE_H
#define MPTP_COMMON_ATOMIC_FILE_H

#include <string>

#include "mptp/common/status.h"

namespace mptp {

/// @brief Writes `text` to `path` atomically; kInputError naming `what`, the
///        file and the system's reason on failure.
Status writeFileAtomically(const std::string& path, const std::string& text, const std::string& what);

}  // namespace mptp

#endif  // MPTP_COMMON_ATOMIC_FILE_H
