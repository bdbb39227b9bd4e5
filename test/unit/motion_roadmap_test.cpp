// Tests of the roadmap: deterministic for a seed, samples where they belong,
// edges collision-free, doors closed until opened.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>

#include "mptp/motion/roadmap.h"

using mptp::motion::Roadmap;
using mptp::motion::RoadmapNode;
using mptp::motion::RoadmapOptions;
using mptp::world::World;

namespace {
World load(const std::string& name) {
  auto w = World::load(std::string(MPTP_SOURCE_DIR) + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk()) << w.status().message();
  return std::move(w).value();
}
std::vector<int> componentOf(const Roadmap& rm, int from) {
  std::vector<int> comp(rm.nodes().size(), 0);
  std::queue<int> q;
  q.push(from);
  comp[static_cast<size_t>(from)] = 1;
  while (!q.empty()) {
    const int n = q.front();
    q.pop();
    for (const auto& e : rm.edges(n))
      if (!comp[static_cast<size_t>(e.to)]) {
        comp[static_cast<size_t>(e.to)] = 1;
        q.push(e.to);
      }
  }
  return comp;
}
}  // namespace

TEST(Roadmap, SameSeedSameRoadmapDifferentSeedDifferent) {
  World w = load("office");
  RoadmapOptions o;
  o.seed = 7;
  auto a = Roadmap::build(w, o), b = Roadmap::build(w, o);
  ASSERT_TRUE(a.isOk()) << a.status().message();
  ASSERT_TRUE(b.isOk());
  ASSERT_EQ(a->nodes().size(), b->nodes().size());
  ASSERT_EQ(a->edgeCount(), b->edgeCount());
  for (size_t i = 0; i < a->nodes().size(); ++i) {
    EXPECT_EQ(a->nodes()[i].pose, b->nodes()[i].pose);
    ASSERT_EQ(a->edges(static_cast<int>(i)).size(), b->edges(static_cast<int>(i)).size());
    for (size_t k = 0; k < a->edges(static_cast<int>(i)).size(); ++k)
      EXPECT_EQ(a->edges(static_cast<int>(i))[k].to, b->edges(static_cast<int>(i))[k].to);
  }
  o.seed = 8;
  auto c = Roadmap::build(w, o);
  ASSERT_TRUE(c.isOk());
  EXPECT_NE(a->nodes()[1].pose, c->nodes()[1].pose);
}

TEST(Roadmap, ConstructionStopsAtItsDeadline) {
  World w = load("office");
  RoadmapOptions o;
  o.deadline = std::chrono::steady_clock::now();
  auto late = Roadmap::build(w, o);
  ASSERT_FALSE(late.isOk());
  EXPECT_EQ(late.status().code(), mptp::StatusCode::kTimeLimit);
  EXPECT_NE(late.status().message().find("stopped at the deadline"), std::string::npos) << late.status().message();
  // A deadline that is not reached changes nothing.
  o.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  auto a = Roadmap::build(w, o);
  o.deadline.reset();
  auto b = Roadmap::build(w, o);
  ASSERT_TRUE(a.isOk() && b.isOk());
  ASSERT_EQ(a->nodes().size(), b->nodes().size());
  EXPECT_EQ(a->edgeCount(), b->edgeCount());
}

TEST(Roadmap, SamplesAverageDPerSquareMetreOfFreeSpaceAndRegionsGetTheOnesInside) {
  // The paper's d: "an average of d samples per square metre", over the whole
  // map; a region's pose instantiations are the samples that fall inside it.
  World w = load("office");
  for (double d : {1.0, 1.5, 2.0}) {
    RoadmapOptions o;
    o.density = d;
    auto rm = Roadmap::build(w, o);
    ASSERT_TRUE(rm.isOk()) << rm.status().message();
    EXPECT_EQ(rm->node(0).kind, RoadmapNode::Kind::kStart);
    // The free area is the part of the map where the robot's disc fits.
    const double map_area = w.mapSpec().width * w.mapSpec().height;
    EXPECT_GT(rm->freeArea(), 0.2 * map_area);
    EXPECT_LT(rm->freeArea(), map_area);
    long uniform = 0, in_regions = 0;
    for (const auto& n : rm->nodes()) {
      if (n.kind == RoadmapNode::Kind::kFree) {
        ++uniform;
        EXPECT_EQ(n.region, "");
      }
      if (n.kind == RoadmapNode::Kind::kRegion) ++in_regions;
      EXPECT_TRUE(w.isPointFree(n.pose.head<2>(), w.robot().radius + o.clearance_margin));
    }
    // Every uniform sample is a free-space or a region node; top-ups add at most
    // min_region_samples per region they were needed in.
    const long topped = static_cast<long>(rm->toppedUpRegions()) * o.min_region_samples;
    EXPECT_EQ(uniform + in_regions, std::lround(d * rm->freeArea()) + topped) << "d=" << d;
    // Each region holds its samples, and at least min_region_samples of them.
    double region_area = 0;
    for (const auto& r : w.regions()) {
      region_area += std::abs(mptp::world::polygonSignedArea(r.polygon));
      int sampled = 0;
      for (int id : rm->regionNodes(r.name)) {
        EXPECT_EQ(w.regionAt(rm->node(id).pose.head<2>()), r.name);
        sampled += rm->node(id).kind == RoadmapNode::Kind::kRegion;
      }
      EXPECT_GE(sampled, o.min_region_samples) << r.name << " d=" << d;
    }
    // Uniform sampling puts about d per m² into the regions too (their area is
    // an upper bound on their free area): the count is at most d * area plus
    // five standard deviations of a Poisson count, and the top-ups.
    EXPECT_LE(static_cast<double>(in_regions), d * region_area + 5.0 * std::sqrt(d * region_area) + topped)
        << "d=" << d;
  }
}

TEST(Roadmap, DensityScalesTheWholeRoadmap) {
  World w = load("office");
  RoadmapOptions o;
  o.density = 1.0;
  auto one = Roadmap::build(w, o);
  o.density = 2.0;
  auto two = Roadmap::build(w, o);
  ASSERT_TRUE(one.isOk());
  ASSERT_TRUE(two.isOk());
  EXPECT_DOUBLE_EQ(one->freeArea(), two->freeArea());
  const double ratio = static_cast<double>(two->nodes().size()) / static_cast<double>(one->nodes().size());
  EXPECT_GT(ratio, 1.9);  // twice the samples, up to the few fixed nodes (start, door fronts, top-ups)
  EXPECT_LT(ratio, 2.1);
}

class RoadmapOnWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(RoadmapOnWorld, EdgesAreCollisionFreeSymmetricAndConnectEveryRegion) {
  World w = load(GetParam());
  auto rm = Roadmap::build(w, RoadmapOptions{});
  ASSERT_TRUE(rm.isOk());
  size_t directed = 0;
  for (const auto& n : rm->nodes()) {
    for (const auto& e : rm->edges(n.id)) {
      ++directed;
      const auto& m = rm->node(e.to);
      EXPECT_LE(e.length, rm->options().connection_radius + 1e-9);
      EXPECT_TRUE(w.isSegmentFree(n.pose.head<2>(), m.pose.head<2>(), w.robot().radius));
      bool back = false;
      for (const auto& f : rm->edges(e.to)) back |= f.to == n.id;
      EXPECT_TRUE(back);
    }
  }
  EXPECT_EQ(directed, 2 * rm->edgeCount());
  const auto comp = componentOf(*rm, rm->startNode());
  for (const auto& r : w.regions()) {
    int reached = 0;
    for (int id : rm->regionNodes(r.name)) reached += comp[static_cast<size_t>(id)];
    EXPECT_GT(reached, 0) << "region " << r.name << " is not connected to the start";
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, RoadmapOnWorld, ::testing::Values("office", "corridor", "willow"));

TEST(Roadmap, AutomaticDoorsAreClosedInTheStaticRoadmap) {
  World w = load("corridor");
  auto rm = Roadmap::build(w, RoadmapOptions{});
  ASSERT_TRUE(rm.isOk()) << rm.status().message();
  for (const auto& d : w.doors()) {
    if (d.opening != mptp::world::Door::Opening::kAutomatic) continue;
    const int a = rm->doorFrontNode(d.name, -1), b = rm->doorFrontNode(d.name, +1);
    ASSERT_GE(a, 0);
    ASSERT_GE(b, 0);
    EXPECT_EQ(rm->node(a).region, d.from);
    EXPECT_EQ(rm->node(b).region, d.to);
    // No static edge crosses the closed door.
    const mptp::world::Segment leaf = d.leaf();
    for (const auto& n : rm->nodes())
      for (const auto& e : rm->edges(n.id))
        EXPECT_FALSE(mptp::world::segmentsIntersect({n.pose.head<2>(), rm->node(e.to).pose.head<2>()}, leaf))
            << d.name;
  }
}

TEST(Roadmap, BadOptionsAreRejected) {
  World w = load("office");
  RoadmapOptions o;
  o.density = 0;
  auto rm = Roadmap::build(w, o);
  ASSERT_FALSE(rm.isOk());
  EXPECT_NE(rm.status().message().find("density"), std::string::npos);
}
