#include "mptp/motion/motion_context.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mptp/motion/stable_hash.h"

namespace mptp {
namespace motion {

const char* const kBlockedEditPrefix = "blocked:";

bool isBlockedEdit(const std::string& edit) { return edit.rfind(kBlockedEditPrefix, 0) == 0; }

Result<BlockedDisc> parseBlockedEdit(const std::string& edit) {
  const std::string where = "roadmap edit '" + edit + "'";
  const std::string format = " (expected blocked:X,Y,R: centre and radius in metres, map frame, R > 0)";
  if (!isBlockedEdit(edit)) return Status::inputError(where + ": does not start with 'blocked:'" + format);
  const std::string body = edit.substr(std::strlen(kBlockedEditPrefix));
  std::vector<std::string> fields;
  size_t begin = 0;
  while (true) {
    const size_t comma = body.find(',', begin);
    fields.push_back(body.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (fields.size() != 3)
    return Status::inputError(where + ": " + std::to_string(fields.size()) + " comma-separated field" +
                              (fields.size() == 1 ? "" : "s") + " after 'blocked:', need 3" + format);
  static const char* const kNames[3] = {"X", "Y", "R"};
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const std::string& f = fields[static_cast<size_t>(i)];
    const char* s = f.c_str();
    char* end = nullptr;
    errno = 0;
    v[i] = std::strtod(s, &end);
    while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
    if (f.empty() || end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v[i]))
      return Status::inputError(where + ": field " + std::to_string(i + 1) + " (" + kNames[i] + ") '" + f +
                                "' is not a finite number" + format);
  }
  if (!(v[2] > 0))
    return Status::inputError(where + ": radius R " + fields[2] + " must be > 0 m" + format);
  BlockedDisc d;
  d.x = v[0];
  d.y = v[1];
  d.radius = v[2];
  return d;
}

namespace {
/// The shortest %g form of v that strtod reads back as exactly v.
std::string shortest(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}
}  // namespace

std::string formatBlockedEdit(const BlockedDisc& d) {
  return std::string(kBlockedEditPrefix) + shortest(d.x) + "," + shortest(d.y) + "," + shortest(d.radius);
}

Status splitRoadmapEdits(const std::set<std::string>& edits, std::set<std::string>* doors,
                         std::set<BlockedDisc>* blocked) {
  doors->clear();
  blocked->clear();
  for (const auto& e : edits) {
    if (!isBlockedEdit(e)) {
      doors->insert(e);
      continue;
    }
    auto d = parseBlockedEdit(e);
    if (!d) return d.status();
    blocked->insert(*d);
  }
  return Status::ok();
}

std::set<std::string> joinRoadmapEdits(const std::set<std::string>& doors, const std::set<BlockedDisc>& blocked) {
  std::set<std::string> out = doors;
  for (const auto& d : blocked) out.insert(formatBlockedEdit(d));
  return out;
}

bool MotionContext::operator==(const MotionContext& o) const {
  return node == o.node && std::memcmp(belief.mean.data(), o.belief.mean.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(belief.cov.data(), o.belief.cov.data(), 9 * sizeof(double)) == 0 && open_doors == o.open_doors &&
         blocked == o.blocked;
}

std::uint64_t MotionContext::hash() const {
  StableHasher h;
  h.i64(node).matrix(belief.mean).matrix(belief.cov).u64(open_doors.size());
  for (const auto& d : open_doors) h.str(d);
  // Appended only when present, so contexts without blocks hash as before.
  if (!blocked.empty()) {
    h.str(kBlockedEditPrefix).u64(blocked.size());
    for (const auto& b : blocked) h.f64(b.x).f64(b.y).f64(b.radius);
  }
  return h.value();
}

}  // namespace motion
}  // namespace mptp
