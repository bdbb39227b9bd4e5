#include "mptp/task/semantic_attachment.h"

#include <cstring>

namespace mptp {
namespace task {

namespace {

void mix(std::size_t* h, std::size_t v) {
  *h ^= v + 0x9e3779b97f4a7c15ULL + (*h << 6) + (*h >> 2);
}

std::size_t hashDouble(double d) {
  if (d == 0.0) return 0;  // +0 and -0 compare equal
  std::uint64_t bits = 0;
  std::memcpy(&bits, &d, sizeof(bits));
  return std::hash<std::uint64_t>()(bits);
}

}  // namespace

std::size_t GeometricContext::hash() const {
  std::size_t h = std::hash<std::string>()(location);
  mix(&h, std::hash<int>()(roadmap_node));
  for (double v : mean) mix(&h, hashDouble(v));
  for (double v : covariance) mix(&h, hashDouble(v));
  for (const auto& e : roadmap_edits) {
    mix(&h, static_cast<std::size_t>(e.kind));
    mix(&h, std::hash<std::string>()(e.door));
    mix(&h, hashDouble(e.disc.x));
    mix(&h, hashDouble(e.disc.y));
    mix(&h, hashDouble(e.disc.radius));
  }
  mix(&h, std::hash<std::string>()(extension_key));
  for (double v : extension) mix(&h, hashDouble(v));
  return h;
}

bool GeometricContext::operator==(const GeometricContext& o) const {
  return location == o.location && roadmap_node == o.roadmap_node && mean == o.mean &&
         covariance == o.covariance && roadmap_edits == o.roadmap_edits &&
         extension_key == o.extension_key && extension == o.extension;
}

std::vector<Result<AttachmentAnswer>> SemanticAttachment::evaluateBatch(const std::vector<AttachmentQuery>& queries,
                                                                        const GeometricContext& in) {
  std::vector<Result<AttachmentAnswer>> out;
  out.reserve(queries.size());
  for (const auto& q : queries) out.push_back(evaluate(q, in));
  return out;
}

std::vector<Result<AttachmentAnswer>> SemanticAttachment::evaluateEach(
    const std::vector<AttachmentQuery>& queries, const std::vector<const GeometricContext*>& contexts) {
  std::vector<Result<AttachmentAnswer>> out;
  out.reserve(queries.size());
  for (size_t i = 0; i < queries.size() && i < contexts.size();) {
    size_t j = i + 1;
    while (j < queries.size() && j < contexts.size() && contexts[j] == contexts[i]) ++j;
    const std::vector<AttachmentQuery> part(queries.begin() + static_cast<long>(i),
                                            queries.begin() + static_cast<long>(j));
    std::vector<Result<AttachmentAnswer>> ans = evaluateBatch(part, *contexts[i]);
    for (size_t k = 0; k < part.size(); ++k)
      out.push_back(k < ans.size() ? std::move(ans[k])
                                   : Result<AttachmentAnswer>(Status::internal(name() + ": no answer to a batched query")));
    i = j;
  }
  return out;
}

double AttachmentValues::get(const std::string& name) const {
  if (name == "external") return external;
  if (name == "bound") return bound;
  if (name == "length") return length.value_or(0.0);
  if (name == "sum_trace") return sum_trace.value_or(0.0);
  if (name == "goal_trace") return goal_trace.value_or(0.0);
  auto it = extras.find(name);
  return it == extras.end() ? 0.0 : it->second;
}

bool AttachmentValues::has(const std::string& name) const {
  if (name == "external" || name == "bound") return true;
  if (name == "length") return length.has_value();
  if (name == "sum_trace") return sum_trace.has_value();
  if (name == "goal_trace") return goal_trace.has_value();
  return extras.count(name) != 0;
}

void AttachmentValues::set(const std::string& name, double value) {
  if (name == "external") external = value;
  else if (name == "bound") bound = value;
  else if (name == "length") length = value;
  else if (name == "sum_trace") sum_trace = value;
  else if (name == "goal_trace") goal_trace = value;
  else extras[name] = value;
}

std::map<std::string, double> AttachmentValues::byName() const {
  std::map<std::string, double> out = extras;
  out["external"] = external;
  out["bound"] = bound;
  if (length) out["length"] = *length;
  if (sum_trace) out["sum_trace"] = *sum_trace;
  if (goal_trace) out["goal_trace"] = *goal_trace;
  return out;
}

AttachmentValues AttachmentValues::fromNames(const std::map<std::string, double>& values) {
  AttachmentValues v;
  for (const auto& [name, x] : values) v.set(name, x);
  return v;
}

bool AttachmentValues::operator==(const AttachmentValues& o) const {
  return external == o.external && bound == o.bound && length == o.length && sum_trace == o.sum_trace &&
         goal_trace == o.goal_trace && extras == o.extras;
}

std::vector<AttachmentValues> SemanticAttachment::lowerBoundBatch(
    const std::vector<AttachmentQuery>& queries) const {
  std::vector<AttachmentValues> out;
  out.reserve(queries.size());
  for (const auto& q : queries) out.push_back(lowerBound(q));
  return out;
}

Status SemanticAttachment::configureFromFile(const std::string& path) {
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return Status::notFound("cannot open attachment configuration '" + path + "'");
  } catch (const YAML::Exception& e) {
    return Status::inputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                              std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return configure(node, path);
}

AttachmentRegistry::AttachmentRegistry() { detail::registerBuiltinAttachments(*this); }

AttachmentRegistry& AttachmentRegistry::instance() {
  static AttachmentRegistry registry;
  return registry;
}

Status AttachmentRegistry::add(const std::string& name, AttachmentFactory factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!factory) return Status::inputError("attachment '" + name + "': empty factory");
  if (!factories_.emplace(name, std::move(factory)).second) {
    return Status::inputError("attachment '" + name + "' is already registered");
  }
  return Status::ok();
}

Result<std::unique_ptr<SemanticAttachment>> AttachmentRegistry::create(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = factories_.find(name);
  if (it == factories_.end()) {
    std::string known;
    for (const auto& kv : factories_) known += (known.empty() ? "" : ", ") + kv.first;
    return Status::notFound("unknown attachment '" + name + "' (registered: " + known + ")");
  }
  return it->second();
}

std::vector<std::string> AttachmentRegistry::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& kv : factories_) out.push_back(kv.first);
  return out;
}

}  // namespace task
}  // namespace mptp
