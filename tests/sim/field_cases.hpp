// Bad values for every field of a JSON input file, for the table-driven loader tests: from a
// good document and the list of the loader's fields with their rules, one case per field and
// kind of bad value (missing, wrong type, out of range, overflowing), each the file's text
// with that one edit and the message the loader must give after "FILE: ".
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "support/temp_dir.hpp"

namespace biped9::test {

enum class Rule {
  positive,      // > 0
  positive_max,  // > 0 and <= hi
  non_negative,  // >= 0
  fraction,      // in [0, 1] (com_fraction)
  range,         // in [lo, hi]
  vector,        // `size` numbers
  count,         // an integer in [lo, hi]
  text,          // a string
  object,        // a nested object
};

struct Field {
  std::string path;  // dotted, as messages name it: "leg1.thigh.mass", "integrator.dt"
  Rule rule;
  bool required = false;
  double lo = 0, hi = 0;  // range, count, positive_max
  int size = 0;           // vector
};

struct FieldCase {
  std::string name;     // the test's name: "leg1_thigh_mass_Negative"
  std::string text;     // the file
  std::string message;  // the error after "FILE: " (an overflow: how it starts)
};

inline std::string show(double x) {
  return nlohmann::json(x).dump();
}

// The cases of `fields` in `good`; `prefix` starts each name ("" or "walk_").
inline std::vector<FieldCase> field_cases(const nlohmann::json& good,
                                          const std::vector<Field>& fields,
                                          const std::string& prefix = "") {
  const std::string kOverflow = "@OVERFLOW@";
  std::vector<FieldCase> out;
  for (const Field& f : fields) {
    std::string pointer = "/" + f.path, id = prefix + f.path;
    for (char& c : pointer) c = c == '.' ? '/' : c;
    for (char& c : id) c = c == '.' ? '_' : c;
    const nlohmann::json::json_pointer at(pointer);
    // One case: `good` with the field set to `value` (or removed when it is discarded).
    const auto add = [&](const std::string& what, const nlohmann::json& value,
                         const std::string& reason) {
      nlohmann::json doc = good;
      if (value.is_discarded())
        doc[at.parent_pointer()].erase(at.back());
      else
        doc[at] = value;
      std::string text = doc.dump();
      if (const auto p = text.find('"' + kOverflow + '"'); p != std::string::npos)
        text.replace(p, kOverflow.size() + 2, "1e999");
      out.push_back({id + "_" + what, text, f.path + ": " + reason});
    };
    const nlohmann::json removed(nlohmann::json::value_t::discarded);
    if (f.required) add("Missing", removed, "missing");
    switch (f.rule) {
      case Rule::text:
        add("Number", 7, "must be a string");
        continue;
      case Rule::object: {
        add("NotAnObject", 5, "must be an object");
        nlohmann::json extra = good[at];
        extra["extra"] = 1;
        add("UnknownKey", extra, "");
        out.back().message = f.path + ".extra: unknown key";
        continue;
      }
      case Rule::vector: {
        const std::string shape = "must be an array of " + std::to_string(f.size) + " numbers";
        add("NotAnArray", 1.0, shape);
        add("Short", std::vector<double>(f.size - 1, 0.0), shape);
        nlohmann::json v = std::vector<double>(f.size, 0.0);
        const std::string last = std::to_string(f.size - 1);
        v[f.size - 1] = "0";
        add("ElementString", v, "element " + last + " must be a number");
        v[f.size - 1] = kOverflow;
        add("ElementOverflow", v, "");
        out.back().message = f.path + "[" + last + "]: malformed JSON: number overflow";
        continue;
      }
      case Rule::count: {
        add("Fraction", f.lo + 0.5, "must be an integer");
        add("String", "1", "must be an integer");
        const auto range = [&](double n) {
          return "must be from " + std::to_string(int(f.lo)) + " to " + std::to_string(int(f.hi)) +
                 " (got " + std::to_string(int(n)) + ")";
        };
        add("Below", int(f.lo) - 1, range(f.lo - 1));
        add("Above", int(f.hi) + 1, range(f.hi + 1));
        continue;
      }
      default:
        break;
    }
    // The numbers.
    add("String", "1", "must be a number");
    add("Null", nullptr, "must be a number");
    add("Overflow", kOverflow, "malformed JSON: number overflow");
    switch (f.rule) {
      case Rule::positive_max: {
        // One range for either end: zero, negative and too large read alike.
        const std::string range = "must be above 0 and at most " + show(f.hi) + " (got ";
        add("Above", 10 * f.hi, range + show(10 * f.hi) + ")");
        add("Zero", 0.0, range + "0.0)");
        add("Negative", -1.0, range + "-1.0)");
        break;
      }
      case Rule::positive:
        add("Zero", 0.0, "must be positive (got 0.0)");
        add("Negative", -1.0, "must be positive (got -1.0)");
        break;
      case Rule::non_negative:
        add("Negative", -1.0, "must not be negative (got -1.0)");
        break;
      case Rule::fraction:
        add("Below", -0.1, "must lie in [0, 1]");
        add("Above", 1.5, "must lie in [0, 1]");
        break;
      case Rule::range: {
        const std::string range = "must be from " + show(f.lo) + " to " + show(f.hi) + " (got ";
        add("Below", f.lo / 10, range + show(f.lo / 10) + ")");
        add("Above", f.hi * 10, range + show(f.hi * 10) + ")");
        break;
      }
      default:
        break;
    }
  }
  return out;
}

// LOAD(file) on the case's text must throw InputError: "FILE: " and the case's message, one line.
template <class Load>
void expect_refused(const FieldCase& c, Load&& load) {
  TempDir dir;
  const std::string file = dir.file("bad.json", c.text);
  try {
    load(file);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string expected = file + ": " + c.message, what = e.what();
    EXPECT_EQ(what.substr(0, expected.size()), expected);
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// LOAD(text) on each case's text must throw InputError holding its message.
template <class Load>
void expect_texts_refused(std::initializer_list<std::pair<const char*, const char*>> cases,
                          Load&& load) {
  for (const auto& [text, message] : cases) {
    try {
      load(text);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace biped9::test
