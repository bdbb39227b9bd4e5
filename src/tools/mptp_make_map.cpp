// mptp_make_map WORLD.yaml [WORLD.yaml ...]
// Generates each world's occupancy map (map_server YAML + PGM) from its world
// file, at the path the world file's map.yaml names: the single source of truth.
#include <cstdio>
#include <string>

#include "mptp/world/world.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mptp_make_map WORLD.yaml [WORLD.yaml ...]\n");
    return 3;
  }
  for (int i = 1; i < argc; ++i) {
    auto world = mptp::world::World::loadSpec(argv[i]);
    if (!world) {
      std::fprintf(stderr, "mptp_make_map: %s\n", world.status().message().c_str());
      return 3;
    }
    const auto map = world->generateMap();
    const std::string& yaml = world->mapSpec().yaml_path;
    const std::string image = world->name() + ".pgm";
    mptp::Status s = map.save(yaml, image);
    if (!s) {
      std::fprintf(stderr, "mptp_make_map: %s\n", s.message().c_str());
      return 3;
    }
    std::printf("%s: wrote %s (%dx%d cells at %.3f m)\n", argv[i], yaml.c_str(), map.width(), map.height(),
                map.resolution());
  }
  return 0;
}
