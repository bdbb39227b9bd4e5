#include "mptp/common/resource_path.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

namespace mptp {

namespace {

std::mutex g_mutex;
std::string g_explicit;

/// True if `dir` holds the package.xml of the package named mptp.
bool isPackage(const std::string& dir) {
  std::ifstream in(dir + "/package.xml");
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str().find("<name>mptp</name>") != std::string::npos;
}

std::vector<std::string> splitList(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string dirName(const std::string& p) {
  const auto slash = p.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : p.substr(0, slash);
}

std::string findPackage() {
  if (const char* env = std::getenv("MPTP_PACKAGE_DIR"))
    if (*env) return env;
  if (const char* rpp = std::getenv("ROS_PACKAGE_PATH")) {
    for (const auto& e : splitList(rpp, ':')) {
      if (isPackage(e)) return e;
      if (isPackage(e + "/mptp")) return e + "/mptp";
    }
  }
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n > 0) {
    buf[n] = '\0';
    // <prefix>/lib/mptp/<tool> -> <prefix>
    const std::string prefix = dirName(dirName(dirName(buf)));
    if (isPackage(prefix + "/share/mptp")) return prefix + "/share/mptp";
    std::ifstream catkin(prefix + "/.catkin");
    std::string sources;
    if (catkin && std::getline(catkin, sources))
      for (const auto& s : splitList(sources, ';'))
        if (isPackage(s)) return s;
  }
  return "";
}

}  // namespace

std::string packageDirectory() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_explicit.empty()) return g_explicit;
  static const std::string found = findPackage();
  return found;
}

void setPackageDirectory(const std::string& dir) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_explicit = dir;
}

std::string resolveResource(const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  const std::string dir = packageDirectory();
  return dir.empty() ? path : dir + "/" + path;
}

}  // namespace mptp
