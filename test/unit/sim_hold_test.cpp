// The simulator's lockstep holds (sim/sim_hold.h) and its scan ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mptp/common/angles.h"
#include "mptp/sim/sim_hold.h"

namespace mptp {
namespace sim {

TEST(SimHolds, TheEarliestHoldStopsTheClockUntilReleasedOrExpired) {
  SimHolds holds(10.0);
  EXPECT_TRUE(holds.allows(5.0, 0.0));  // nobody holds
  EXPECT_TRUE(holds.hold("/ekf", 1.0, 0.0));
  EXPECT_FALSE(holds.hold("/ekf", 1.5, 0.1));  // a renewal, not a new holder
  EXPECT_TRUE(holds.hold("/executor", 2.0, 0.1));
  EXPECT_TRUE(holds.allows(1.5, 0.2));
  EXPECT_FALSE(holds.allows(1.6, 0.2));  // the EKF's hold (1.5) is the earliest
  holds.hold("/ekf", 0.0, 0.3);          // released
  EXPECT_EQ(holds.size(), 1u);
  EXPECT_TRUE(holds.allows(2.0, 0.3));
  EXPECT_FALSE(holds.allows(2.1, 0.3));
  std::vector<std::string> dropped;
  EXPECT_TRUE(holds.allows(2.1, 10.2, &dropped));  // not renewed for 10.1 s of wall time
  EXPECT_EQ(dropped, std::vector<std::string>{"/executor"});
  EXPECT_EQ(holds.size(), 0u);
}

TEST(ScanRanges, EachHitGoesToTheRayOfItsBearingAndTheRestAreInfinite) {
  const int rays = 181;
  const double fov = mptp::kPi;
  std::vector<Eigen::Vector2d> hits = {{2.0, 0.0}, {0.0, 1.5}, {0.0, -3.0}};
  const std::vector<float> r = scanRanges(hits, rays, fov);
  ASSERT_EQ(r.size(), 181u);
  EXPECT_FLOAT_EQ(r[90], 2.0f);   // straight ahead
  EXPECT_FLOAT_EQ(r[180], 1.5f);  // +pi/2
  EXPECT_FLOAT_EQ(r[0], 3.0f);    // -pi/2
  int finite = 0;
  for (float v : r) finite += std::isfinite(v) ? 1 : 0;
  EXPECT_EQ(finite, 3);
  EXPECT_EQ(r[45], std::numeric_limits<float>::infinity());
}

}  // namespace sim
}  // namespace mptp
