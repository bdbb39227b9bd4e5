#include "mptp/task/roadmap_edit.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace mptp {
namespace task {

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

RoadmapEdit RoadmapEdit::openDoor(std::string name) {
  RoadmapEdit e;
  e.kind = Kind::kOpenDoor;
  e.door = std::move(name);
  return e;
}

RoadmapEdit RoadmapEdit::blocked(const BlockedDisc& d) {
  RoadmapEdit e;
  e.kind = Kind::kBlockedDisc;
  e.disc = d;
  return e;
}

std::string RoadmapEdit::toString() const { return kind == Kind::kOpenDoor ? door : formatBlockedEdit(disc); }

Result<RoadmapEdit> parseRoadmapEdit(const std::string& text) {
  if (text.empty()) return Status::inputError("roadmap edit '': empty (expected a door name or blocked:X,Y,R)");
  if (!isBlockedEdit(text)) return RoadmapEdit::openDoor(text);
  auto d = parseBlockedEdit(text);
  if (!d) return d.status();
  return RoadmapEdit::blocked(*d);
}

}  // namespace task
}  // namespace mptp
