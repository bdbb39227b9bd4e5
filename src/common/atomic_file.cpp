#include "mptp/common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace mptp {

Status writeFileAtomically(const std::string& path, const std::string& text, const std::string& what) {
  std::error_code ec;
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  if (ec) return Status::inputError(what + " '" + path + "': cannot create its folder: " + ec.message());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) return Status::inputError(what + " '" + tmp + "': cannot write: " + std::strerror(errno));
    f << text;
    f.flush();
    if (!f) return Status::inputError(what + " '" + tmp + "': write failed: " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    return Status::inputError(what + " '" + path + "': cannot replace it: " + std::strerror(errno));
  return Status::ok();
}

}  // namespace mptp
