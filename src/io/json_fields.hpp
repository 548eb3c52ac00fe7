// Validated reading of one JSON object of an input file: every field is required unless read
// with a default, every number must be finite, and a key that nothing read is refused.
// Errors are InputError("FILE: path.to.field: reason"); a parse error names where it happened
// ("FILE: torso.com[1]: malformed JSON: …"), a key given twice is refused.
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/input_error.hpp"

namespace biped9::io {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, std::string file, std::string path);

  // Parses FILE as one JSON object (unreadable, empty, malformed or not an object: refused);
  // a leading UTF-8 byte order mark is skipped.
  static nlohmann::json parse_file(const std::string& file);
  // Parses TEXT the same way; NAME stands for the file in messages.
  static nlohmann::json parse_text(const std::string& text, const std::string& name);

  double number(const std::string& key) const;
  double positive(const std::string& key) const;
  double non_negative(const std::string& key) const;
  // A number from MIN to MAX (inclusive).
  double in_range(const std::string& key, double min, double max) const;
  double number_or(const std::string& key, double fallback) const;
  int count(const std::string& key, int min, int max) const;
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;
  bool has(const std::string& key) const { return object_.contains(key); }
  // A fixed-size array of finite numbers.
  Eigen::VectorXd vector(const std::string& key, int size) const;
  // An array of [x, y] pairs of finite numbers.
  std::vector<Eigen::Vector2d> points(const std::string& key) const;
  JsonFields child(const std::string& key) const;
  // An array of at most MAX elements, each read by the caller (with element(key, i)).
  const nlohmann::json& array(const std::string& key, std::size_t max) const;
  // Element I of the array KEY as an object, its fields named "key[i].field".
  JsonFields element(const std::string& key, std::size_t i) const;

  // Throws for the first key of the object that no accessor has read.
  void reject_unknown() const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  const nlohmann::json& at(const std::string& key) const;
  std::string where(const std::string& key) const;

  const nlohmann::json& object_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

}  // namespace biped9::io
