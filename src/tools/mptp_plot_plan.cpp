// mptp_plot_plan --world W --out OUT.png [--set KEY=VALUE ...] [--cols N] [--ppm PIXELS_PER_M]
//                PANEL [--panel PANEL ...]
// PANEL options (each --panel starts a new panel; the first is implicit):
//   --plan FILE.json            a plan of `mptp_plan --json` (steps[].motion_plan)
//   --from REGION|start --to T[,T2...] --mode mptp|petlon|sigma_euclidean [--seed N]
//                               direct BeliefPrm queries chained from the start
//                               (an automatic door as target is goto_door)
//   --traces FILE.csv           Monte Carlo traces (mptp_monte_carlo) of true poses
//   --title TEXT                panel title (default: the mode / file name)
//   --sigma K                   ellipse size in standard deviations (default 2)
//
// Renders the map (world::renderWorld), the roadmap samples (small black dots),
// the planned path and the covariance ellipses (x-y part, K sigma) at every
// node, and optionally the true-state traces of Monte Carlo runs (green: no
// collision, red: collided, ending in an x). Panels are laid out in a grid.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/execution/monte_carlo.h"
#include "mptp/motion/belief_prm.h"
#include "mptp/world/render.h"

namespace {

namespace ex = mptp::execution;
using mptp::world::Vec2;

std::string src(const std::string& rel) {
  if (rel.empty() || rel.front() == '/') return rel;
  std::ifstream f(rel);
  if (f) return rel;  // relative to the working directory if it exists there
  return mptp::resolveResource(rel);
}

int usage() {
  std::cerr << "usage: mptp_plot_plan --world W --out OUT.png [--set K=V ...] [--cols N] [--ppm PX_PER_M]\n"
               "         [--plan FILE.json | --from REGION|start --to T[,T...] --mode MODE [--seed N]]\n"
               "         [--traces FILE.csv] [--title TEXT] [--sigma K] [--panel ...]\n";
  return 3;
}

struct Panel {
  std::string plan_json, from, to, mode = "mptp", traces, title, seed;
  double sigma = 2.0;
};

struct Trace {
  bool collided = false;
  std::vector<Vec2> points;
};


std::map<int, Trace> loadTraces(const std::string& path, std::string* err) {
  std::map<int, Trace> out;
  std::ifstream in(path);
  if (!in) {
    *err = path + ": cannot open the traces file";
    return out;
  }
  std::string line;
  std::getline(in, line);  // header: run,collided,t,true_x,true_y,...
  while (std::getline(in, line)) {
    const auto f = mptp::splitList(line);
    if (f.size() < 5) continue;
    Trace& t = out[std::atoi(f[0].c_str())];
    t.collided = f[1] == "1";
    t.points.emplace_back(std::atof(f[3].c_str()), std::atof(f[4].c_str()));
  }
  return out;
}

void text(cv::Mat& img, const std::string& s, cv::Point o, double size, cv::Scalar c, int thick = 1) {
  cv::putText(img, s, o, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(255, 255, 255), thick + 3, cv::LINE_AA);
  cv::putText(img, s, o, cv::FONT_HERSHEY_SIMPLEX, size, c, thick, cv::LINE_AA);
}

void drawEllipse(mptp::world::WorldCanvas& canvas, const Eigen::Vector2d& c, const Eigen::Matrix2d& cov, double k,
                 cv::Scalar colour) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (cov + cov.transpose()));
  const Eigen::Vector2d ax = es.eigenvalues().cwiseMax(0.0).cwiseSqrt() * k;
  std::vector<cv::Point> pts;
  for (int i = 0; i < 48; ++i) {
    const double a = 2.0 * M_PI * i / 48.0;
    const Eigen::Vector2d p = c + es.eigenvectors() * Eigen::Vector2d(ax(0) * std::cos(a), ax(1) * std::sin(a));
    pts.push_back(canvas.toPixel(p));
  }
  cv::polylines(canvas.image(), std::vector<std::vector<cv::Point>>{pts}, true, colour, 1, cv::LINE_AA);
}

struct PanelData {
  std::vector<ex::PlanLeg> legs;
  double cost = 0;
  bool has_cost = false;
  std::string label;
};

mptp::Result<PanelData> panelData(const Panel& p, mptp::motion::BeliefPrm& prm) {
  PanelData d;
  if (!p.plan_json.empty()) {
    auto pf = ex::loadPlanJson(p.plan_json);
    if (!pf) return pf.status();
    for (const auto& s : pf->steps)
      if (!s.waypoints.empty()) d.legs.push_back(s);
    d.cost = pf->cost;
    d.has_cost = true;
    std::string name = p.plan_json.substr(p.plan_json.find_last_of('/') + 1);
    d.label = name;
    return d;
  }
  if (p.to.empty()) return d;  // traces only
  auto mode = mptp::motion::parseCostMode(p.mode);
  if (!mode) return mode.status();
  std::vector<ex::PlanLeg> steps;
  auto step = [&](const std::string& target) {
    ex::PlanLeg s;
    const auto* door = prm.world().findDoor(target);
    s.action = door && door->opening == mptp::world::Door::Opening::kAutomatic ? "goto_door" : "goto_region";
    s.target = target;
    s.args = {target};
    return s;
  };
  if (!p.from.empty() && p.from != "start" && p.from != prm.world().robot().start_region) steps.push_back(step(p.from));
  for (const auto& t : mptp::splitList(p.to)) steps.push_back(step(t));
  auto answers = ex::replayPlan(prm, steps, *mode);
  if (!answers) return answers.status();
  const size_t skip = steps.size() - mptp::splitList(p.to).size();
  for (size_t i = skip; i < answers->size(); ++i) {
    const auto& a = (*answers)[i];
    if (!a.found) return mptp::Status(mptp::StatusCode::kInfeasible, "no path to " + a.query.target);
    d.legs.push_back(ex::legFromAnswer(a, steps[i].action));
    d.cost += a.cost;
  }
  d.has_cost = true;
  d.label = p.mode;
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_path, out_path;
  std::map<std::string, std::string> overrides;
  int cols = 0;
  double ppm = 0;
  std::vector<Panel> panels(1);
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    Panel& p = panels.back();
    std::string v;
    mptp::Status s;
    if (a == "--world") s = mptp::assign(args.value(), &world_path);
    else if (a == "--out") s = mptp::assign(args.value(), &out_path);
    else if (a == "--cols") s = mptp::assign(args.integer(0), &cols);
    else if (a == "--ppm") s = mptp::assign(args.number(0.0), &ppm);
    else if (a == "--set") {
      s = mptp::assign(args.value(), &v);
      const auto eq = v.find('=');
      if (s && eq == std::string::npos) return usage();
      if (s) overrides[v.substr(0, eq)] = v.substr(eq + 1);
    } else if (a == "--panel") panels.emplace_back();
    else if (a == "--plan") s = mptp::assign(args.value(), &p.plan_json);
    else if (a == "--from") s = mptp::assign(args.value(), &p.from);
    else if (a == "--to") s = mptp::assign(args.value(), &p.to);
    else if (a == "--mode") s = mptp::assign(args.value(), &p.mode);
    else if (a == "--seed") s = mptp::assign(args.value(), &overrides["observation_seed"]);
    else if (a == "--traces") s = mptp::assign(args.value(), &p.traces);
    else if (a == "--title") s = mptp::assign(args.value(), &p.title);
    else if (a == "--sigma") s = mptp::assign(args.number(0.0, false), &p.sigma);
    else if (a == "-h" || a == "--help") { usage(); return 0; }
    else { std::cerr << "error: unknown argument '" << a << "'\n"; return usage(); }
    if (!s) { std::cerr << "error: " << s.message() << "\n"; return 3; }
  }
  if (world_path.empty() || out_path.empty()) return usage();
  auto prm = mptp::motion::BeliefPrm::create(src(world_path), src("config/belief.yaml"), src("config/belief_prm.yaml"),
                                             overrides);
  if (!prm) {
    std::cerr << "error: " << prm.status().toString() << "\n";
    return 3;
  }
  const auto& world = (*prm)->world();
  mptp::world::RenderOptions ro;
  ro.pixels_per_metre = ppm;
  ro.draw_title = false;
  ro.margin_px = 24;

  std::vector<cv::Mat> images;
  for (const auto& p : panels) {
    auto data = panelData(p, **prm);
    if (!data) {
      std::cerr << "error: " << data.status().toString() << "\n";
      return 3;
    }
    auto canvas = mptp::world::renderWorld(world, ro);
    cv::Mat& img = canvas.image();
    const double s = canvas.scale();
    // Roadmap samples.
    for (const auto& n : (*prm)->roadmap().nodes())
      cv::circle(img, canvas.toPixel(n.pose.head<2>()), std::max(1, static_cast<int>(s / 20)), cv::Scalar(0, 0, 0),
                 cv::FILLED);
    // Monte Carlo traces.
    int runs = 0, collided = 0;
    if (!p.traces.empty()) {
      std::string err;
      const auto traces = loadTraces(p.traces, &err);
      if (!err.empty()) {
        std::cerr << "error: " << err << "\n";
        return 3;
      }
      for (const auto& [run, t] : traces) {
        (void)run;
        ++runs;
        collided += t.collided ? 1 : 0;
        std::vector<cv::Point> pts;
        for (const auto& q : t.points) pts.push_back(canvas.toPixel(q));
        const cv::Scalar c = t.collided ? cv::Scalar(40, 40, 220) : cv::Scalar(40, 160, 40);
        cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, false, c, 1, cv::LINE_AA);
        if (t.collided && !pts.empty()) {
          const int r = std::max(3, static_cast<int>(s / 6));
          cv::line(img, pts.back() + cv::Point(-r, -r), pts.back() + cv::Point(r, r), c, 2, cv::LINE_AA);
          cv::line(img, pts.back() + cv::Point(-r, r), pts.back() + cv::Point(r, -r), c, 2, cv::LINE_AA);
        }
      }
    }
    // Path and covariance ellipses.
    double length = 0, final_trace = 0, sum_trace = 0;
    const cv::Scalar path_colour(200, 90, 0), ell_colour(180, 0, 180);
    for (const auto& leg : data->legs) {
      std::vector<cv::Point> pts;
      for (size_t i = 0; i < leg.waypoints.size(); ++i) {
        pts.push_back(canvas.toPixel(leg.waypoints[i].head<2>()));
        if (i > 0) {
          length += (leg.waypoints[i] - leg.waypoints[i - 1]).head<2>().norm();
          if (i < leg.covariances.size()) sum_trace += leg.covariances[i].trace();
        }
      }
      cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, false, path_colour, 2, cv::LINE_AA);
      for (size_t i = 0; i < leg.waypoints.size(); ++i) {
        cv::circle(img, pts[i], std::max(2, static_cast<int>(s / 10)), path_colour, cv::FILLED, cv::LINE_AA);
        if (i < leg.covariances.size() && p.sigma > 0)
          drawEllipse(canvas, leg.waypoints[i].head<2>(), leg.covariances[i].topLeftCorner<2, 2>(), p.sigma,
                      ell_colour);
      }
      if (!leg.covariances.empty()) final_trace = leg.covariances.back().trace();
    }
    // Header strip: title and numbers.
    const int header = 64;
    cv::Mat framed(img.rows + header, img.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    img.copyTo(framed(cv::Rect(0, header, img.cols, img.rows)));
    std::string title = p.title.empty() ? data->label : p.title;
    text(framed, title, cv::Point(10, 24), 0.7, cv::Scalar(0, 0, 0), 2);
    std::ostringstream l1;
    l1 << std::fixed << std::setprecision(2);
    if (!data->legs.empty())
      l1 << "cost " << data->cost << "  length " << length << " m  sum tr " << sum_trace << "  final tr(S) "
         << std::setprecision(3) << final_trace;
    if (runs > 0) l1 << (data->legs.empty() ? "" : "  |  ") << "MC: " << collided << "/" << runs << " collide";
    text(framed, l1.str(), cv::Point(10, 50), 0.5, cv::Scalar(40, 40, 40));
    // Legend: a footer strip below the map.
    std::vector<std::pair<std::string, cv::Scalar>> items;
    if (!data->legs.empty()) {
      items.emplace_back("planned path", path_colour);
      std::ostringstream e;
      e << p.sigma << "-sigma x-y covariance";
      if (p.sigma > 0) items.emplace_back(e.str(), ell_colour);
    }
    if (runs > 0) {
      items.emplace_back("true trace, no collision", cv::Scalar(40, 160, 40));
      items.emplace_back("true trace, collides (x)", cv::Scalar(40, 40, 220));
    }
    items.emplace_back("roadmap sample", cv::Scalar(0, 0, 0));
    const int item_w = 235, per_row = std::max(1, (framed.cols - 20) / item_w);
    const int footer = 22 * ((static_cast<int>(items.size()) + per_row - 1) / per_row) + 8;
    cv::Mat full(framed.rows + footer, framed.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    framed.copyTo(full(cv::Rect(0, 0, framed.cols, framed.rows)));
    for (size_t i = 0; i < items.size(); ++i) {
      const int lx = 10 + static_cast<int>(i % per_row) * item_w;
      const int ly = framed.rows + 18 + 22 * static_cast<int>(i / per_row);
      cv::line(full, cv::Point(lx, ly - 5), cv::Point(lx + 22, ly - 5), items[i].second, 2, cv::LINE_AA);
      text(full, items[i].first, cv::Point(lx + 28, ly), 0.45, cv::Scalar(0, 0, 0));
    }
    framed = full;
    images.push_back(framed);
  }
  const int n = static_cast<int>(images.size());
  if (cols <= 0) cols = n;
  const int rows = (n + cols - 1) / cols;
  int w = 0, h = 0;
  const int gap = 8;
  for (const auto& im : images) {
    w = std::max(w, im.cols);
    h = std::max(h, im.rows);
  }
  for (auto& im : images) {
    if (im.cols == w && im.rows == h) continue;
    cv::Mat padded(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    im.copyTo(padded(cv::Rect(0, 0, im.cols, im.rows)));
    im = padded;
  }
  cv::Mat out(rows * h + (rows - 1) * gap, cols * w + (cols - 1) * gap, CV_8UC3, cv::Scalar(200, 200, 200));
  for (int i = 0; i < n; ++i)
    images[static_cast<size_t>(i)].copyTo(out(cv::Rect((i % cols) * (w + gap), (i / cols) * (h + gap), w, h)));
  mptp::Status st = mptp::world::writePng(out, out_path);
  if (!st) {
    std::cerr << "error: " << st.message() << "\n";
    return 3;
  }
  std::cout << "wrote " << out_path << " (" << out.cols << "x" << out.rows << ")\n";
  return 0;
}
