// Tests of the world model: the shipped worlds, map conversions, geometric
// queries, and errors on malformed world files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <queue>
#include <set>
#include <string>

#include "mptp/world/world.h"

using mptp::world::Cell;
using mptp::world::Door;
using mptp::world::DoorState;
using mptp::world::OccupancyMap;
using mptp::world::RegionKind;
using mptp::world::Vec2;
using mptp::world::World;

namespace {

const std::string kSrc = MPTP_SOURCE_DIR;

World loadWorld(const std::string& name) {
  auto w = World::load(kSrc + "/config/worlds/" + name + ".yaml");
  EXPECT_TRUE(w.isOk()) << w.status().message();
  return std::move(w).value();
}

// Cells reachable from `start` by a disc of `radius` (4-connected flood fill).
std::vector<char> reachable(const World& w, const Vec2& start, double radius) {
  const OccupancyMap& m = w.map();
  std::vector<char> seen(static_cast<size_t>(m.width()) * m.height(), 0);
  std::queue<Cell> q;
  const Cell s = m.worldToMap(start);
  q.push(s);
  seen[static_cast<size_t>(s.row) * m.width() + s.col] = 1;
  const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop();
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.col + dc[k], c.row + dr[k]};
      if (!m.inBounds(n)) continue;
      auto& flag = seen[static_cast<size_t>(n.row) * m.width() + n.col];
      if (flag) continue;
      if (m.clearance(m.mapToWorld(n)) <= radius) continue;
      flag = 1;
      q.push(n);
    }
  }
  return seen;
}

bool isReachable(const World& w, const std::vector<char>& seen, const Vec2& p) {
  const Cell c = w.map().worldToMap(p);
  return seen[static_cast<size_t>(c.row) * w.map().width() + c.col] != 0;
}

// Length of the free run along the segment a→b [m], sampled every cm.
double freeSpanAlong(const World& w, const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  double best = 0, run = 0;
  const int n = static_cast<int>(len / 0.01);
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
    if (!w.map().isBlocked(w.map().worldToMap(p))) {
      run += len / n;
      best = std::max(best, run);
    } else {
      run = 0;
    }
  }
  return best;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

// ---------------------------------------------------------------------------
// Shipped worlds
// ---------------------------------------------------------------------------

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsAndMapEqualsGeneratorOutput) {
  World w = loadWorld(GetParam());
  const OccupancyMap generated = w.generateMap();
  EXPECT_EQ(w.map().countDifferences(generated), 0)
      << "maps/" << GetParam() << ".pgm is stale: run mptp_make_map config/worlds/" << GetParam() << ".yaml";
  EXPECT_TRUE(w.map() == generated);
}

TEST_P(ShippedWorld, EveryRegionIsFreeAndReachableFromTheStart) {
  World w = loadWorld(GetParam());
  const Vec2 start(w.robot().start.x(), w.robot().start.y());
  ASSERT_TRUE(w.isPointFree(start, w.robot().radius));
  EXPECT_FALSE(w.robot().start_region.empty()) << "the start pose lies in no region";
  const auto seen = reachable(w, start, w.robot().radius);
  for (const auto& r : w.regions()) {
    EXPECT_TRUE(w.isPointFree(r.center(), w.robot().radius)) << r.name;
    EXPECT_TRUE(isReachable(w, seen, r.center())) << "region " << r.name << " is unreachable";
    EXPECT_EQ(w.regionAt(r.center()), r.name);
  }
}

TEST_P(ShippedWorld, LandmarksFaceFreeSpaceAndNamesAreLowerCase) {
  World w = loadWorld(GetParam());
  std::set<int> tags;
  for (const auto& l : w.landmarks()) {
    const Vec2 front = Vec2(l.x, l.y) + 0.6 * Vec2(std::cos(l.yaw), std::sin(l.yaw));
    EXPECT_TRUE(w.isPointFree(front, w.robot().radius)) << l.id << " faces a wall";
    EXPECT_TRUE(w.hasLineOfSight(front, l)) << l.id;
    EXPECT_TRUE(tags.insert(l.tag_id).second);
    EXPECT_GT(l.tag_size, 0.0);
  }
  for (const auto& r : w.regions())
    for (char c : r.name) EXPECT_FALSE(std::isupper(static_cast<unsigned char>(c))) << r.name;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld, ::testing::Values("office", "corridor", "willow"));

TEST(OfficeWorld, MatchesThePaper) {
  World w = loadWorld("office");
  EXPECT_DOUBLE_EQ(w.mapSpec().width, 36.0);
  EXPECT_DOUBLE_EQ(w.mapSpec().height, 25.0);
  EXPECT_EQ(w.robot().start_region, "s");
  ASSERT_NE(w.findRegion("l"), nullptr);
  EXPECT_DOUBLE_EQ(w.parameter("eta", 0), 3.0);
  for (int i = 1; i <= 9; ++i) {
    const auto* c = w.findRegion("c" + std::to_string(i));
    ASSERT_NE(c, nullptr) << i;
    EXPECT_EQ(c->kind, RegionKind::kCubicle);
    // The doorway: the widest free run along the cubicle's open wall is 2 m.
    const bool top = c->center().y() > 12.5;
    const double y = top ? 19.5 : 5.5;
    const double x0 = c->center().x() - 2.9, x1 = c->center().x() + 2.9;
    EXPECT_NEAR(freeSpanAlong(w, Vec2(x0, y), Vec2(x1, y)), 2.0, 0.06) << c->name;
  }
  // At least six landmarks outside the cubicles.
  int outside = 0;
  for (const auto& l : w.landmarks()) {
    const Vec2 front = Vec2(l.x, l.y) + 0.3 * Vec2(std::cos(l.yaw), std::sin(l.yaw));
    const auto* r = w.findRegion(w.regionAt(front));
    if (r == nullptr || r->kind != RegionKind::kCubicle) ++outside;
  }
  EXPECT_GE(outside, 6);
  // Landmark-rich south corridor, landmark-poor north corridor: count tags in
  // line of sight within 6 m along each.
  auto visible = [&](double y) {
    std::set<std::string> seen;
    for (double x = 9; x <= 27; x += 0.5)
      for (const auto& l : w.landmarks())
        if ((Vec2(l.x, l.y) - Vec2(x, y)).norm() < 6.0 && w.hasLineOfSight(Vec2(x, y), l)) seen.insert(l.id);
    return seen.size();
  };
  EXPECT_GE(visible(8.0), 4u);
  EXPECT_LE(visible(17.0), 1u);
}

TEST(CorridorWorld, MatchesThePaper) {
  World w = loadWorld("corridor");
  EXPECT_DOUBLE_EQ(w.mapSpec().width, 12.0);
  EXPECT_DOUBLE_EQ(w.mapSpec().height, 25.0);
  EXPECT_EQ(w.robot().start_region, "r1");
  EXPECT_DOUBLE_EQ(w.parameter("eta", 0), 0.75);
  std::set<std::string> to_corridor;
  std::set<std::pair<std::string, std::string>> automatic;
  for (const auto& d : w.doors()) {
    EXPECT_DOUBLE_EQ(d.width, 1.0) << d.name;
    if (d.opening == Door::Opening::kAutomatic) {
      automatic.insert({d.from, d.to});
      EXPECT_EQ(w.findRegion(d.from)->kind, RegionKind::kRoom);
      EXPECT_EQ(w.findRegion(d.to)->kind, RegionKind::kRoom);
    } else if (d.to == "corridor") {
      to_corridor.insert(d.from);
    }
    // The doorway's clear width is the door's width.
    const Vec2 across(-std::sin(d.yaw), std::cos(d.yaw));
    EXPECT_NEAR(freeSpanAlong(w, d.center - 1.5 * across, d.center + 1.5 * across), d.width, 0.06) << d.name;
  }
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(to_corridor.count("r" + std::to_string(i))) << i;
  EXPECT_EQ(automatic.size(), 5u);
  EXPECT_TRUE(automatic.count({"r1", "r2"}));
  EXPECT_TRUE(automatic.count({"r2", "r3"}));
  EXPECT_FALSE(w.landmarks().empty());
}

TEST(WillowWorld, MatchesThePaper) {
  World w = loadWorld("willow");
  EXPECT_DOUBLE_EQ(w.mapSpec().width, 58.0);
  EXPECT_DOUBLE_EQ(w.mapSpec().height, 45.0);
  int objects = 0;
  for (const auto& r : w.regions()) objects += r.kind == RegionKind::kObject;
  EXPECT_EQ(objects, 9);
  ASSERT_NE(w.findRegion("person"), nullptr);
  EXPECT_EQ(w.findRegion("person")->kind, RegionKind::kPerson);
}

// ---------------------------------------------------------------------------
// Conversions and queries
// ---------------------------------------------------------------------------

TEST(OccupancyMap, WorldMapConversionsRoundTrip) {
  OccupancyMap m(40, 20, 0.1, Vec2(-1.0, 2.0));
  EXPECT_EQ(m.worldToMap(Vec2(-1.0, 2.0)), (Cell{0, 0}));
  EXPECT_EQ(m.worldToMap(Vec2(-0.95, 2.05)), (Cell{0, 0}));
  EXPECT_EQ(m.worldToMap(Vec2(2.95, 3.95)), (Cell{39, 19}));
  EXPECT_FALSE(m.inBounds(m.worldToMap(Vec2(3.01, 3.0))));
  EXPECT_FALSE(m.inBounds(m.worldToMap(Vec2(-1.01, 3.0))));
  const Vec2 c = m.mapToWorld(Cell{3, 7});
  EXPECT_NEAR(c.x(), -1.0 + 0.35, 1e-12);
  EXPECT_NEAR(c.y(), 2.0 + 0.75, 1e-12);
  for (int col = 0; col < 40; col += 3)
    for (int row = 0; row < 20; row += 2) EXPECT_EQ(m.worldToMap(m.mapToWorld(Cell{col, row})), (Cell{col, row}));
}

TEST(OccupancyMap, SaveLoadRoundTripPreservesCellsAndRowOrder) {
  OccupancyMap m(30, 10, 0.05, Vec2(0, 0));
  m.set(Cell{0, 0}, OccupancyMap::kOccupied);       // bottom-left
  m.set(Cell{29, 9}, OccupancyMap::kUnknown);       // top-right
  m.set(Cell{5, 2}, OccupancyMap::kOccupied);
  const std::string yaml = ::testing::TempDir() + "/rt_map.yaml";
  ASSERT_TRUE(m.save(yaml, "rt_map.pgm").isOk());
  auto loaded = OccupancyMap::load(yaml);
  ASSERT_TRUE(loaded.isOk()) << loaded.status().message();
  EXPECT_TRUE(*loaded == m);
  EXPECT_EQ(loaded->at(Cell{0, 0}), OccupancyMap::kOccupied);
  EXPECT_EQ(loaded->at(Cell{29, 9}), OccupancyMap::kUnknown);
}

TEST(OccupancyMap, ClearanceAndRays) {
  OccupancyMap m(100, 100, 0.1, Vec2(0, 0));
  for (int r = 0; r < 100; ++r) m.set(Cell{50, r}, OccupancyMap::kOccupied);  // wall x in [5.0, 5.1)
  EXPECT_NEAR(m.clearance(Vec2(4.05, 3.0)), 0.9, 0.051);
  EXPECT_NEAR(m.clearance(Vec2(1.05, 5.0)), 1.0, 0.051);  // the map edge counts
  EXPECT_FALSE(m.rayFree(Vec2(1, 1), Vec2(9, 2)));
  EXPECT_TRUE(m.rayFree(Vec2(1, 1), Vec2(4.9, 9)));
  EXPECT_TRUE(m.rayFree(Vec2(6, 1), Vec2(9, 9)));
  EXPECT_FALSE(m.rayFree(Vec2(4.95, 0.5), Vec2(5.15, 9.5)));
}

TEST(WorldQueries, PointSegmentAndLineOfSight) {
  World w = loadWorld("office");
  const double r = w.robot().radius;
  EXPECT_TRUE(w.isPointFree(Vec2(18, 8), r));
  EXPECT_FALSE(w.isPointFree(Vec2(18, 12.5), r));            // inside the island
  EXPECT_FALSE(w.isPointFree(Vec2(18, 10.5 - 0.1), r));      // touching it
  EXPECT_TRUE(w.isPointFree(Vec2(18, 10.5 - r - 0.15), r));
  EXPECT_FALSE(w.isPointFree(Vec2(-1, 5), r));               // outside the map
  EXPECT_TRUE(w.isSegmentFree(Vec2(9, 8), Vec2(27, 8), r));  // along the south corridor
  EXPECT_FALSE(w.isSegmentFree(Vec2(18, 8), Vec2(18, 17), r));  // through the island
  // Into cubicle c3 through its 2 m doorway, but not through its wall.
  EXPECT_TRUE(w.isSegmentFree(Vec2(19, 17), Vec2(19, 22), r));
  EXPECT_FALSE(w.isSegmentFree(Vec2(17, 17), Vec2(17, 22), r));
  const auto* printer = w.findLandmark("printer");
  ASSERT_NE(printer, nullptr);
  EXPECT_TRUE(w.hasLineOfSight(Vec2(11, 7), *printer));
  EXPECT_FALSE(w.hasLineOfSight(Vec2(11, 17), *printer));  // the island is in the way
  EXPECT_EQ(w.regionAt(Vec2(19, 22)), "c3");
  EXPECT_EQ(w.regionAt(Vec2(18, 8)), "");
}

TEST(WorldQueries, AutomaticDoorsBlockUntilOpened) {
  World w = loadWorld("corridor");
  const Door* a1 = w.findDoor("a1");
  ASSERT_NE(a1, nullptr);
  const Vec2 below = a1->approach(-1, 0.8), above = a1->approach(+1, 0.8);
  EXPECT_EQ(w.regionAt(below), "r1");
  EXPECT_EQ(w.regionAt(above), "r2");
  const double r = w.robot().radius;
  EXPECT_FALSE(w.isSegmentFree(below, above, r));
  DoorState open;
  open.open.insert("a1");
  EXPECT_TRUE(w.isSegmentFree(below, above, r, open));
  // Human-opened doors are passable by default, and closed on request.
  const Door* d1 = w.findDoor("d1");
  ASSERT_NE(d1, nullptr);
  EXPECT_TRUE(w.isSegmentFree(d1->approach(-1, 0.8), d1->approach(+1, 0.8), r));
  DoorState closed;
  closed.human_doors_open = false;
  EXPECT_FALSE(w.isSegmentFree(d1->approach(-1, 0.8), d1->approach(+1, 0.8), r, closed));
  // A closed door also blocks line of sight.
  const auto* shelf = w.findLandmark("r1_shelf");
  ASSERT_NE(shelf, nullptr);
  EXPECT_FALSE(w.hasLineOfSight(Vec2(1.5, 6.0), *shelf));
  EXPECT_TRUE(w.hasLineOfSight(Vec2(1.5, 6.0), *shelf, open) ||
              !w.map().rayFree(Vec2(1.5, 6.0), Vec2(shelf->x, shelf->y)));
}

// ---------------------------------------------------------------------------
// Malformed world files: each error names the file, the key and the reason.
// ---------------------------------------------------------------------------

namespace {
std::string officeText() { return readFile(kSrc + "/config/worlds/office.yaml"); }
// Writes the office world with `from` replaced by `to`, next to the real one's
// map (so map.yaml still resolves), and returns the load error message.
std::string loadError(const std::string& file, const std::string& from, const std::string& to) {
  std::string text = officeText();
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  // Keep the map reference valid from the temporary directory.
  const std::string map_line = "yaml: ../../maps/office.yaml";
  const auto mp = text.find(map_line);
  if (mp != std::string::npos) text.replace(mp, map_line.size(), "yaml: " + kSrc + "/maps/office.yaml");
  const std::string path = writeTemp(file, text);
  auto w = World::load(path);
  EXPECT_FALSE(w.isOk());
  if (w.isOk()) return "";
  EXPECT_EQ(w.status().code(), mptp::StatusCode::kInputError);
  EXPECT_NE(w.status().message().find(file), std::string::npos) << w.status().message();
  return w.status().message();
}
}  // namespace

TEST(WorldErrors, MissingKey) {
  const std::string m = loadError("missing_key.yaml", "  radius: 0.18 ", "  radiu: 0.18 ");
  EXPECT_NE(m.find("robot.radius"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
}

TEST(WorldErrors, WrongType) {
  const std::string m = loadError("wrong_type.yaml", "width: 36.0", "width: wide");
  EXPECT_NE(m.find("map.width"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number, found 'wide'"), std::string::npos) << m;
  // The position points at the offending value: its line in the file.
  const std::string text = officeText();
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("width: 36.0"), '\n'));
  EXPECT_NE(m.find(":" + std::to_string(line) + ":"), std::string::npos) << "line " << line << " missing: " << m;
}

TEST(WorldErrors, RegionOutsideTheMap) {
  const std::string m =
      loadError("region_outside.yaml", "box: [33.7, 10.7, 35.6, 14.3]", "box: [33.7, 10.7, 38.6, 14.3]");
  EXPECT_NE(m.find("regions[10]"), std::string::npos) << m;
  EXPECT_NE(m.find("'l' lies outside the map"), std::string::npos) << m;
}

TEST(WorldErrors, DuplicateLandmarkId) {
  const std::string m = loadError("dup_landmark.yaml", "id: vending_machine", "id: printer");
  EXPECT_NE(m.find("landmarks[1].id"), std::string::npos) << m;
  EXPECT_NE(m.find("duplicate landmark id 'printer'"), std::string::npos) << m;
}

TEST(WorldErrors, UnknownRegionKind) {
  const std::string m = loadError("region_kind.yaml", "{name: c3, kind: cubicle,", "{name: c3, kind: cubical,");
  EXPECT_NE(m.find("regions[3].kind"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown region kind 'cubical'"), std::string::npos) << m;
}

TEST(WorldErrors, UpperCaseName) {
  const std::string m = loadError("upper.yaml", "name: c3,", "name: C3,");
  EXPECT_NE(m.find("lower case"), std::string::npos) << m;
}

TEST(WorldErrors, UnreadableImage) {
  // A map YAML whose image does not exist.
  const std::string map_yaml = writeTemp("broken_map.yaml",
                                         "image: no_such_image.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  std::string text = officeText();
  const std::string map_line = "yaml: ../../maps/office.yaml";
  text.replace(text.find(map_line), map_line.size(), "yaml: " + map_yaml);
  const std::string path = writeTemp("unreadable_image.yaml", text);
  auto w = World::load(path);
  ASSERT_FALSE(w.isOk());
  const std::string& m = w.status().message();
  EXPECT_NE(m.find("unreadable_image.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("map.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("no_such_image.pgm"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot read image"), std::string::npos) << m;
}

TEST(WorldErrors, NotYamlAndMissingFile) {
  auto w = World::load(writeTemp("garbage.yaml", "name: [unclosed\n"));
  ASSERT_FALSE(w.isOk());
  EXPECT_NE(w.status().message().find("garbage.yaml"), std::string::npos);
  auto w2 = World::load("/nonexistent/world.yaml");
  ASSERT_FALSE(w2.isOk());
  EXPECT_NE(w2.status().message().find("cannot open"), std::string::npos);
}

TEST(WorldErrors, AMapOrImageThatIsNoRegularFileIsRefusedWithoutReadingIt) {
  // A device would block a reader (/dev/stdin) or never end (/dev/zero).
  const std::string map_yaml = writeTemp("device_map.yaml",
                                         "image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  std::string text = officeText();
  const std::string map_line = "yaml: ../../maps/office.yaml";
  text.replace(text.find(map_line), map_line.size(), "yaml: " + map_yaml);
  auto w = World::load(writeTemp("device_image.yaml", text));
  ASSERT_FALSE(w.isOk());
  EXPECT_EQ(w.status().code(), mptp::StatusCode::kInputError);
  EXPECT_NE(w.status().message().find("/dev/zero"), std::string::npos) << w.status().message();
  EXPECT_NE(w.status().message().find("not a regular file"), std::string::npos) << w.status().message();
  text = officeText();
  text.replace(text.find(map_line), map_line.size(), "yaml: /tmp");
  w = World::load(writeTemp("folder_map.yaml", text));
  ASSERT_FALSE(w.isOk());
  EXPECT_NE(w.status().message().find("not a regular file (a folder)"), std::string::npos) << w.status().message();
}
