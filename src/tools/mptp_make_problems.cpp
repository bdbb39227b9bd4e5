// mptp_make_problems [--source-dir DIR] [--check]
//
// Writes pddl/<domain>/problems/*.pddl and pddl/<domain>/tables/*.yaml from
// config/worlds/*.yaml (see mptp/task/problem_generator.h). With --check it
// writes nothing and exits 1 if any shipped file differs from what the
// worlds generate (a stale fixture), 0 otherwise; 3 on input errors.
#include <sys/stat.h>

#include <cerrno>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "mptp/common/cli.h"
#include "mptp/common/resource_path.h"
#include "mptp/common/status.h"
#include "mptp/task/problem_generator.h"

namespace {

bool makeDirs(const std::string& path) {
  std::string cur;
  std::stringstream ss(path);
  std::string part;
  if (!path.empty() && path[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    if (mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string source_dir = mptp::packageDirectory();
  bool check = false;
  mptp::ArgReader args(argc, argv);
  while (args.next()) {
    const std::string a = args.arg();
    mptp::Status s;
    if (a == "--source-dir") s = mptp::assign(args.value(), &source_dir);
    else if (a == "--check") check = true;
    else {
      std::cerr << "usage: " << argv[0] << " [--source-dir DIR] [--check]\n";
      return static_cast<int>(mptp::StatusCode::kInputError);
    }
    if (!s) {
      std::cerr << "error: " << s.message() << "\n";
      return static_cast<int>(mptp::StatusCode::kInputError);
    }
  }
  auto files = mptp::task::generateProblemFiles(source_dir);
  if (!files) {
    std::cerr << "error: " << files.status().message() << "\n";
    return static_cast<int>(mptp::StatusCode::kInputError);
  }
  int stale = 0;
  for (const auto& f : *files) {
    const std::string path = source_dir + "/" + f.path;
    if (check) {
      std::ifstream in(path);
      std::stringstream ss;
      ss << in.rdbuf();
      if (!in || ss.str() != f.content) {
        std::cout << "stale: " << f.path << "\n";
        ++stale;
      }
      continue;
    }
    const auto slash = path.find_last_of('/');
    if (!makeDirs(path.substr(0, slash))) {
      std::cerr << "error: cannot create directory for " << path << "\n";
      return static_cast<int>(mptp::StatusCode::kInputError);
    }
    std::ofstream out(path);
    out << f.content;
    if (!out) {
      std::cerr << "error: cannot write " << path << "\n";
      return static_cast<int>(mptp::StatusCode::kInputError);
    }
    std::cout << "wrote " << f.path << "\n";
  }
  if (check) {
    std::cout << (stale ? "stale files: " + std::to_string(stale) : std::string("all generated files are up to date")) << "\n";
    return stale ? 1 : 0;
  }
  return 0;
}
