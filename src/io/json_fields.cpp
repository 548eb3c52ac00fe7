#include "io/json_fields.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/utf8_bom.hpp"

namespace biped9::io {

JsonFields::JsonFields(const nlohmann::json& object, std::string file, std::string path)
    : object_(object), file_(std::move(file)), path_(std::move(path)) {}

nlohmann::json JsonFields::parse_file(const std::string& file) {
  if (std::filesystem::is_directory(file)) throw InputError(file + ": is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_text(text.str(), file);
}

namespace {

// Where the parser is: the key or element index at each level, for messages ("torso.com[1]"),
// and the keys seen in each object, to refuse a duplicate one.
struct ParsePath {
  struct Level {
    bool array;
    std::string key;  // objects: the last key read
    int index = -1;   // arrays: the element being read
    std::set<std::string> keys;
  };
  std::vector<Level> levels;

  // The path of the value being read; `pending`: inside an array element not yet counted.
  std::string text(bool pending) const {
    std::string out;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const Level& l = levels[i];
      const bool innermost = i + 1 == levels.size();
      if (l.array)
        out += "[" + std::to_string(l.index + (pending && innermost ? 1 : 0)) + "]";
      else if (!l.key.empty())
        out += (out.empty() ? "" : ".") + l.key;
    }
    return out;
  }
  void element() {
    if (!levels.empty() && levels.back().array) ++levels.back().index;
  }
};

}  // namespace

nlohmann::json JsonFields::parse_text(const std::string& file_text, const std::string& name) {
  const std::string_view text = without_bom(file_text);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(name + ": is empty");
  using Event = nlohmann::json::parse_event_t;
  ParsePath path;
  const auto track = [&](int, Event event, nlohmann::json& parsed) {
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        path.element();
        path.levels.push_back({event == Event::array_start, "", -1, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        path.levels.pop_back();
        break;
      case Event::key: {
        ParsePath::Level& l = path.levels.back();
        l.key = parsed.get<std::string>();
        if (!l.keys.insert(l.key).second)
          throw InputError(name + ": " + path.text(false) + ": duplicate key");
        break;
      }
      case Event::value:
        path.element();
        break;
    }
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, track);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();  // "[json.exception.parse_error.101] parse error at …"
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    // Inside a value (an overflowing number, a bad literal) the element is not yet counted.
    const bool in_value = e.id == 406 || what.find("while parsing value") != std::string::npos;
    const std::string where = path.text(in_value);
    throw InputError(name + ": " + (where.empty() ? "" : where + ": ") + "malformed JSON: " + what);
  }
  if (!j.is_object()) throw InputError(name + ": must hold one JSON object");
  return j;
}

std::string JsonFields::where(const std::string& key) const {
  return file_ + ": " + (path_.empty() ? key : path_ + "." + key);
}

void JsonFields::fail(const std::string& key, const std::string& reason) const {
  throw InputError(where(key) + ": " + reason);
}

const nlohmann::json& JsonFields::at(const std::string& key) const {
  auto it = object_.find(key);
  if (it == object_.end()) fail(key, "missing");
  read_.insert(key);
  return *it;
}

double JsonFields::number(const std::string& key) const {
  const nlohmann::json& v = at(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double JsonFields::positive(const std::string& key) const {
  const double x = number(key);
  if (!(x > 0.0)) fail(key, "must be positive (got " + nlohmann::json(x).dump() + ")");
  return x;
}

double JsonFields::non_negative(const std::string& key) const {
  const double x = number(key);
  if (x < 0.0) fail(key, "must not be negative (got " + nlohmann::json(x).dump() + ")");
  return x;
}

double JsonFields::in_range(const std::string& key, double min, double max) const {
  const double x = number(key);
  if (x < min || x > max)
    fail(key, "must be from " + nlohmann::json(min).dump() + " to " + nlohmann::json(max).dump() +
                  " (got " + nlohmann::json(x).dump() + ")");
  return x;
}

double JsonFields::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int JsonFields::count(const std::string& key, int min, int max) const {
  const nlohmann::json& v = at(key);
  // Out of range before a fraction: 1e12 is a whole number too large, not a fraction.
  if (!v.is_number()) fail(key, "must be an integer");
  if (const double x = v.get<double>(); x < min || x > max)
    fail(key, "must be from " + std::to_string(min) + " to " + std::to_string(max) + " (got " +
                  v.dump() + ")");
  if (!v.is_number_integer()) fail(key, "must be an integer");
  return int(v.get<long long>());
}

std::string JsonFields::text(const std::string& key) const {
  const nlohmann::json& v = at(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string JsonFields::text_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

Eigen::VectorXd JsonFields::vector(const std::string& key, int size) const {
  const nlohmann::json& v = at(key);
  if (!v.is_array() || int(v.size()) != size)
    fail(key, "must be an array of " + std::to_string(size) + " numbers");
  Eigen::VectorXd out(size);
  for (int i = 0; i < size; ++i) {
    if (!v[i].is_number()) fail(key, "element " + std::to_string(i) + " must be a number");
    out(i) = v[i].get<double>();
    if (!std::isfinite(out(i))) fail(key, "element " + std::to_string(i) + " must be finite");
  }
  return out;
}

std::vector<Eigen::Vector2d> JsonFields::points(const std::string& key) const {
  const nlohmann::json& v = at(key);
  if (!v.is_array()) fail(key, "must be an array of [x, y] points");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const nlohmann::json& p = v[i];
    const std::string at = "point " + std::to_string(i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      fail(key, at + " must be an array of 2 numbers [x, y]");
    out.emplace_back(p[0].get<double>(), p[1].get<double>());
    if (!out.back().allFinite()) fail(key, at + " must be finite");
  }
  return out;
}

JsonFields JsonFields::child(const std::string& key) const {
  const nlohmann::json& v = at(key);
  if (!v.is_object()) fail(key, "must be an object");
  return JsonFields(v, file_, path_.empty() ? key : path_ + "." + key);
}

const nlohmann::json& JsonFields::array(const std::string& key, std::size_t max) const {
  const nlohmann::json& v = at(key);
  if (!v.is_array() || v.size() > max)
    fail(key, "must be an array of at most " + std::to_string(max) + " elements");
  return v;
}

JsonFields JsonFields::element(const std::string& key, std::size_t i) const {
  const std::string name = key + "[" + std::to_string(i) + "]";
  const nlohmann::json& v = array(key, std::size_t(-1)).at(i);
  if (!v.is_object()) fail(name, "must be an object");
  return JsonFields(v, file_, path_.empty() ? name : path_ + "." + name);
}

void JsonFields::reject_unknown() const {
  for (auto it = object_.begin(); it != object_.end(); ++it)
    if (!read_.count(it.key())) fail(it.key(), "unknown key");
}

}  // namespace biped9::io
