// sim_bench [--seconds S] [--rates 200,500,1000] [--worlds office,corridor,willow] [--csv FILE]
//
// Speed of the simulator core's physics alone (issue 12 item 1: >= 20x real
// time on one core in the office world): sim::BulletWorld::step with no
// camera and no scan, the robot driving a scripted sequence of twists (a
// slalom: forward with alternating turns, a turn on the spot), the world's
// other robots moving. Reported per world and physics rate: sim seconds per
// wall second (the real-time factor reached), wall time per physics step,
// and whether the robot touched anything. One thread; the machine's other
// load adds noise.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_machine.h"
#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/sim/bullet_world.h"
#include "mptp/world/world.h"

namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60.0;
  std::string rates_text = "200,500,1000", worlds_text = "office,corridor,willow",
              csv = "bench/out/sim_bench.csv";
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--seconds") s = mptp::assign(args.number(), &seconds);
    else if (a == "--rates") s = mptp::assign(args.value(), &rates_text);
    else if (a == "--worlds") s = mptp::assign(args.value(), &worlds_text);
    else if (a == "--csv") s = mptp::assign(args.value(), &csv);
    else s = mptp::Status::inputError("unknown option '" + a + "'");
    if (!s) {
      std::fprintf(stderr, "error: %s\n", s.message().c_str());
      return 3;
    }
  }
  std::vector<double> rates;
  for (const auto& r : splitList(rates_text)) {
    try {
      rates.push_back(std::stod(r));
    } catch (const std::exception&) {
      std::fprintf(stderr, "error: --rates: '%s' is not a number\n", r.c_str());
      return 3;
    }
  }
  const std::string root = mptp::packageDirectory();
  std::ofstream out(csv);
  out << "world,physics_rate,sim_seconds,wall_seconds,real_time_factor,us_per_physics_step,contacts\n";
  std::printf("sim_bench: %s; BulletWorld::step only (no camera, no scan), %.0f sim s per row, one thread\n",
              mptp::bench::machine().c_str(), seconds);
  std::printf("%-9s | %8s | %10s | %13s | %14s | %8s\n", "world", "rate Hz", "wall s", "x real time",
              "us/physics step", "contacts");
  for (const auto& name : splitList(worlds_text)) {
    auto w = mptp::world::World::load(root + "/config/worlds/" + name + ".yaml");
    if (!w) {
      std::fprintf(stderr, "%s\n", w.status().toString().c_str());
      return 3;
    }
    for (double rate : rates) {
      mptp::sim::SimOptions o;
      o.physics_rate = rate;
      auto made = mptp::sim::BulletWorld::create(*w, o);
      if (!made) {
        std::fprintf(stderr, "%s\n", made.status().toString().c_str());
        return 3;
      }
      mptp::sim::BulletWorld& sim = **made;
      const int steps = static_cast<int>(seconds / o.time_step);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < steps; ++i) {
        // A slalom of 8 s periods: 6 s forward with a gentle turn (alternating
        // sides), 2 s turning on the spot.
        const double t = i * o.time_step;
        const int period = static_cast<int>(t / 8.0);
        const double phase = t - 8.0 * period;
        mptp::sim::Twist cmd{0.3, (period % 2 == 0 ? 0.2 : -0.2)};
        if (phase >= 6.0) cmd = mptp::sim::Twist{0.0, 1.0};
        sim.setCommand(cmd);
        sim.step(o.time_step);
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double sim_s = steps * o.time_step;
      const double physics_steps = sim_s * rate;
      std::printf("%-9s | %8.0f | %10.3f | %13.1f | %14.2f | %8ld\n", name.c_str(), rate, wall, sim_s / wall,
                  1e6 * wall / physics_steps, sim.contactCount());
      out << name << "," << rate << "," << sim_s << "," << wall << "," << sim_s / wall << ","
          << 1e6 * wall / physics_steps << "," << sim.contactCount() << "\n";
    }
  }
  return 0;
}
