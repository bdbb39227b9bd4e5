// rostest: world_server_node publishes the world's occupancy grid and markers,
// latched, and they agree with the world file loaded here independently.
#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <set>

#include "mptp/world/world.h"

namespace {
std::string g_world_file;

template <typename Msg>
typename Msg::ConstPtr waitLatched(const std::string& topic) {
  ros::NodeHandle nh;
  // Latched: a late subscriber still receives the message.
  return ros::topic::waitForMessage<Msg>(topic, nh, ros::Duration(30.0));
}
}  // namespace

TEST(WorldServer, PublishesTheMapLatched) {
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk()) << world.status().message();
  ros::Duration(0.5).sleep();  // subscribe late on purpose
  auto grid = waitLatched<nav_msgs::OccupancyGrid>("/map");
  ASSERT_TRUE(grid != nullptr) << "no map received";
  EXPECT_EQ(grid->header.frame_id, "map");
  EXPECT_EQ(static_cast<int>(grid->info.width), world->map().width());
  EXPECT_EQ(static_cast<int>(grid->info.height), world->map().height());
  EXPECT_FLOAT_EQ(grid->info.resolution, static_cast<float>(world->map().resolution()));
  ASSERT_EQ(grid->data.size(), world->map().data().size());
  EXPECT_TRUE(std::equal(grid->data.begin(), grid->data.end(), world->map().data().begin()));
  // The start cell is free; a cell inside the island is occupied.
  const auto start = world->map().worldToMap({world->robot().start.x(), world->robot().start.y()});
  EXPECT_EQ(grid->data[start.row * grid->info.width + start.col], 0);
  const auto island = world->map().worldToMap({18.0, 12.5});
  EXPECT_EQ(grid->data[island.row * grid->info.width + island.col], 100);
}

TEST(WorldServer, PublishesRegionAndLandmarkMarkers) {
  auto world = mptp::world::World::load(g_world_file);
  ASSERT_TRUE(world.isOk());
  auto markers = waitLatched<visualization_msgs::MarkerArray>("/world_markers");
  ASSERT_TRUE(markers != nullptr);
  std::set<std::string> labels;
  size_t tags = 0;
  for (const auto& m : markers->markers) {
    if (m.ns == "regions" && m.type == visualization_msgs::Marker::TEXT_VIEW_FACING) labels.insert(m.text);
    if (m.ns == "landmarks" && m.type == visualization_msgs::Marker::CUBE) ++tags;
    EXPECT_EQ(m.header.frame_id, "map");
  }
  for (const auto& r : world->regions()) EXPECT_TRUE(labels.count(r.name)) << r.name;
  EXPECT_EQ(tags, world->landmarks().size());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "world_server_test");
  ros::NodeHandle pnh("~");
  pnh.getParam("world_file", g_world_file);
  return RUN_ALL_TESTS();
}
