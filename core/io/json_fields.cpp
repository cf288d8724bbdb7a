#include "io/json_fields.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/errors.hpp"

namespace mps {

namespace {
const nlohmann::json& empty_object() {
  static const nlohmann::json empty = nlohmann::json::object();
  return empty;
}
const nlohmann::json& empty_array() {
  static const nlohmann::json empty = nlohmann::json::array();
  return empty;
}
std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}
std::string shown(const nlohmann::json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}
}  // namespace

JsonFields::JsonFields(const nlohmann::json& object, std::string path, std::string source)
    : object_(object), path_(std::move(path)), source_(std::move(source)) {
  if (!object_.is_object()) {
    throw InputError(source_ + ": " + (path_.empty() ? "the case" : path_) +
                     ": expected a JSON object, got " + shown(object_));
  }
}

std::string JsonFields::where(const std::string& key) const {
  return source_ + ": " + (path_.empty() ? key : path_ + "." + key);
}

void JsonFields::fail(const std::string& key, const std::string& problem) const {
  throw InputError(where(key) + ": " + problem);
}

bool JsonFields::has(const std::string& key) const { return object_.contains(key); }

const nlohmann::json& JsonFields::value(const std::string& key) {
  read_.insert(key);
  return object_.at(key);
}

double JsonFields::number(const std::string& key, double fallback, double min, double max,
                          bool min_exclusive) {
  if (!has(key)) return fallback;
  return required_number(key, min, max, min_exclusive);
}

double JsonFields::required_number(const std::string& key, double min, double max, bool min_exclusive) {
  if (!has(key)) fail(key, "missing (a number is required)");
  const auto& v = value(key);
  if (!v.is_number()) fail(key, shown(v) + " is not a number");
  const double x = v.get<double>();
  const bool below = min_exclusive ? !(x > min) : !(x >= min);
  if (!std::isfinite(x) || below || !(x <= max)) {
    std::ostringstream range;
    range << "must be " << (min_exclusive ? "> " : ">= ") << min << " and <= " << max;
    fail(key, shown(v) + " is out of range (" + range.str() + ")");
  }
  return x;
}

int JsonFields::integer(const std::string& key, int fallback, int min, int max) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_number_integer()) fail(key, shown(v) + " is not an integer");
  // An unsigned value above LLONG_MAX would wrap to a negative long long.
  const bool huge = v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(max);
  const long long x = huge ? max + 1LL : v.get<long long>();
  if (x < min || x > max) {
    fail(key, shown(v) + " is out of range (allowed " + std::to_string(min) + " to " + std::to_string(max) + ")");
  }
  return static_cast<int>(x);
}

bool JsonFields::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_boolean()) fail(key, shown(v) + " is not true or false");
  return v.get<bool>();
}

std::string JsonFields::text(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_string()) fail(key, shown(v) + " is not a string");
  return v.get<std::string>();
}

std::string JsonFields::name(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& allowed) {
  const std::string n = text(key, fallback);
  for (const auto& a : allowed) {
    if (a == n) return n;
  }
  fail(key, "unknown name '" + n + "' (valid: " + join(allowed) + ")");
}

std::vector<std::string> JsonFields::names(const std::string& key, const std::vector<std::string>& fallback,
                                           const std::vector<std::string>& allowed) {
  if (!has(key)) return fallback;
  const auto& v = value(key);
  if (!v.is_array()) fail(key, shown(v) + " is not a list of names (valid: " + join(allowed) + ")");
  std::vector<std::string> result;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string item = key + "." + std::to_string(k);
    if (!v[k].is_string()) fail(item, shown(v[k]) + " is not a name (valid: " + join(allowed) + ")");
    const std::string n = v[k].get<std::string>();
    if (std::find(allowed.begin(), allowed.end(), n) == allowed.end()) {
      fail(item, "unknown name '" + n + "' (valid: " + join(allowed) + ")");
    }
    if (std::find(result.begin(), result.end(), n) != result.end()) fail(item, "'" + n + "' is listed twice");
    result.push_back(n);
  }
  return result;
}

Vec3 JsonFields::required_vector(const std::string& key, int dimension) {
  if (!has(key)) fail(key, "missing (a vector of " + std::to_string(dimension) + " numbers is required)");
  const auto& v = value(key);
  if (!v.is_array() || static_cast<int>(v.size()) != dimension) {
    fail(key, shown(v) + " is not a vector of " + std::to_string(dimension) + " numbers (the case's dimension)");
  }
  Vec3 out = Vec3::Zero();
  for (int a = 0; a < dimension; ++a) {
    if (!v[a].is_number() || !std::isfinite(v[a].get<double>())) {
      fail(key, shown(v) + " has a component that is not a finite number");
    }
    out[a] = v[a].get<double>();
  }
  return out;
}

std::vector<Vec3> JsonFields::vectors(const std::string& key, int dimension) {
  std::vector<Vec3> out;
  if (!has(key)) return out;
  const auto& list = value(key);
  if (!list.is_array()) fail(key, "expected a list of points, got " + shown(list));
  // Each point is checked as a vector field of its own, named key.<index>.
  const std::string path = path_.empty() ? key : path_ + "." + key;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json one = {{std::to_string(i), list[i]}};
    JsonFields entry(one, path, source_);
    out.push_back(entry.required_vector(std::to_string(i), dimension));
  }
  return out;
}

Vec3 JsonFields::vector(const std::string& key, int dimension, const Vec3& fallback) {
  if (!has(key)) return fallback;
  return required_vector(key, dimension);
}

JsonFields JsonFields::object(const std::string& key) {
  const std::string path = path_.empty() ? key : path_ + "." + key;
  if (!has(key)) return JsonFields(empty_object(), path, source_);
  return JsonFields(value(key), path, source_);
}

std::vector<JsonFields> JsonFields::objects(const std::string& key) {
  const std::string path = path_.empty() ? key : path_ + "." + key;
  const auto& v = has(key) ? value(key) : empty_array();
  if (!v.is_array()) fail(key, "expected a list of objects, got " + shown(v));
  std::vector<JsonFields> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.emplace_back(v[i], path + "." + std::to_string(i), source_);
  return out;
}

void JsonFields::finish() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (!read_.count(it.key())) {
      throw InputError(where(it.key()) + ": unknown key (not part of the case format; check its spelling)");
    }
  }
}

}  // namespace mps
