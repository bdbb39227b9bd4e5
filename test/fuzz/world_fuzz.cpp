/**
 * @file world_fuzz.cpp
 * @brief libFuzzer target: the world YAML loader with the map_server YAML
 *        and the map image it names (issue 16 item 1).
 *
 * Input: a world YAML, a line "#### map.yaml", the map YAML, a line
 * "#### map.pgm" and the image's bytes. The three are written to world.yaml,
 * map.yaml and map.pgm in a folder of this process, and World::load reads
 * world.yaml (the seeds name map.yaml, which names map.pgm). Properties,
 * beyond not crashing, leaking or hanging: a rejection carries a message
 * and is an input error; a loaded world's map has the cells its
 * width/height/resolution give, and its start is free.
 */
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_check.h"
#include "mptp/world/world.h"

using namespace mptp;

namespace {

std::string folder() {
  namespace fs = std::filesystem;
  const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  const fs::path dir = base / ("mptp_world_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir.string();
}

void write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = folder();
  if (size > 256 * 1024) return 0;
  const std::string input(reinterpret_cast<const char*>(data), size);
  auto parts = fuzz::splitParts(input, "#### map.yaml", 2);
  const std::string world_yaml = parts[0];
  const std::string rest = parts.size() > 1 ? parts[1] : std::string();
  auto map_parts = fuzz::splitParts(rest, "#### map.pgm", 2);
  write(dir + "/world.yaml", world_yaml);
  write(dir + "/map.yaml", map_parts[0]);
  write(dir + "/map.pgm", map_parts.size() > 1 ? map_parts[1] : std::string());
  auto world = world::World::load(dir + "/world.yaml");
  if (!world) {
    FUZZ_CHECK(world.status().code() == StatusCode::kInputError || world.status().code() == StatusCode::kNotFound,
               world.status().message());
    FUZZ_CHECK(fuzz::saysWhy(world.status().message()), "world rejected without a message");
    return 0;
  }
  const auto& spec = world->mapSpec();
  FUZZ_CHECK(world->map().width() == std::lround(spec.width / spec.resolution) &&
                 world->map().height() == std::lround(spec.height / spec.resolution),
             "the loaded map's size differs from map.width/height/resolution");
  FUZZ_CHECK(world->isPointFree(Vec2(world->robot().start.x(), world->robot().start.y()), world->robot().radius),
             "the loaded world's start is not free");
  for (const auto& r : world->regions()) (void)world->findRegion(r.name);
  return 0;
}
