// mptp_render_world WORLD.yaml OUT.png [--scale PX_PER_M] [--quiet]
// Renders a world (map, labelled regions, landmarks, doors, start) to PNG and
// prints a summary of it.
#include <cstdio>
#include <string>

#include "mptp/common/cli.h"
#include "mptp/world/render.h"

int main(int argc, char** argv) {
  std::string world_path, out_path;
  mptp::world::RenderOptions opt;
  bool quiet = false;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--scale") s = mptp::assign(args.number(), &opt.pixels_per_metre);
    else if (a == "--quiet") quiet = true;
    else if (world_path.empty()) world_path = a;
    else if (out_path.empty()) out_path = a;
    else {
      std::fprintf(stderr, "mptp_render_world: unexpected argument '%s'\n", a.c_str());
      return 3;
    }
    if (!s) {
      std::fprintf(stderr, "mptp_render_world: %s\n", s.message().c_str());
      return 3;
    }
  }
  if (world_path.empty() || out_path.empty() || opt.pixels_per_metre < 0) {
    std::fprintf(stderr, "usage: mptp_render_world WORLD.yaml OUT.png [--scale PX_PER_M] [--quiet]\n");
    return 3;
  }
  auto world = mptp::world::World::load(world_path);
  if (!world) {
    std::fprintf(stderr, "mptp_render_world: %s\n", world.status().message().c_str());
    return 3;
  }
  const auto canvas = mptp::world::renderWorld(*world, opt);
  mptp::Status s = mptp::world::writePng(canvas.image(), out_path);
  if (!s) {
    std::fprintf(stderr, "mptp_render_world: %s\n", s.message().c_str());
    return 3;
  }
  if (!quiet) std::printf("%s", mptp::world::describeWorld(*world).c_str());
  std::printf("rendered %s -> %s (%dx%d px)\n", world_path.c_str(), out_path.c_str(), canvas.image().cols,
              canvas.image().rows);
  return 0;
}
