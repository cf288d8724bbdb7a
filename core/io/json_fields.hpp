// Typed, checked access to one JSON object of a case file. Every key read is
// remembered; finish() refuses the keys nobody asked for, so a misspelt key is
// an error and not a silently ignored setting. Messages name the dotted path.
#pragma once
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "model/particles.hpp"

namespace mps {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, std::string path, std::string source);

  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback, double min, double max, bool min_exclusive = false);
  double required_number(const std::string& key, double min, double max, bool min_exclusive = false);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string name(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed);
  std::string text(const std::string& key, const std::string& fallback);
  // A list of names, each one of allowed (no repeats); fallback when absent.
  std::vector<std::string> names(const std::string& key, const std::vector<std::string>& fallback,
                                 const std::vector<std::string>& allowed);
  // A vector of `dimension` finite components; z is 0 for 2D cases.
  Vec3 vector(const std::string& key, int dimension, const Vec3& fallback);
  Vec3 required_vector(const std::string& key, int dimension);
  // A list of such vectors (a polygon's corners); [] when absent.
  std::vector<Vec3> vectors(const std::string& key, int dimension);
  JsonFields object(const std::string& key);  // {} when absent
  std::vector<JsonFields> objects(const std::string& key);  // [] when absent
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  std::string where(const std::string& key) const;

 private:
  const nlohmann::json& value(const std::string& key);

  const nlohmann::json& object_;
  std::string path_;
  std::string source_;
  std::set<std::string> read_;
};

}  // namespace mps
