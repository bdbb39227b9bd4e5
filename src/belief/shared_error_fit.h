/**
 * @file shared_error_fit.h
 * @brief Private to the observation calibration (observation_calibration.cpp):
 *        the fit of the shared frame errors as two Gauss-Markov components
 *        in the view distance (RepeatCorrelation::SharedFit), in
 *        shared_error_fit.cpp.
 *
 * Not installed: include it, as "shared_error_fit.h", only from those files.
 */
#ifndef MPTP_BELIEF_SHARED_ERROR_FIT_H
#define MPTP_BELIEF_SHARED_ERROR_FIT_H

#include <vector>

#include "mptp/belief/observation_calibration.h"

namespace mptp {
namespace belief {

/// One view of a tag: its group (run, tag), normalised errors and geometry.
struct SharedView {
  int group = 0;
  double e_range = 0.0, e_bearing = 0.0;
  double range = 0.0, bearing = 0.0, viewing = 0.0;
};

/**
 * @brief Fits both quantities' components over `views` (ordered by group):
 *        every pair of a group's views binned in log view distance, the
 *        two exponentials by weighted least squares, the delete-one
 *        jackknife over the groups for the intervals (z: the quantile of
 *        their level). Fills rc's range_shared, bearing_shared and
 *        by_view_distance.
 */
void fitSharedError(const std::vector<SharedView>& views, double z, RepeatCorrelation* rc);

}  // namespace belief
}  // namespace mptp

#endif  // MPTP_BELIEF_SHARED_ERROR_FIT_H
