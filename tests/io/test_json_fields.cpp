// Validated JSON fields: every message names the file and the field's path.
#include <gtest/gtest.h>

#include <string>

#include "io/json_fields.hpp"
#include "support/input_error_of.hpp"

namespace biped9 {
namespace {

std::string parse_error(const std::string& text) {
  return test::input_error_of([&] { io::JsonFields::parse_text(text, "f.json"); });
}

TEST(JsonFields, ParseErrorsNameWhereTheParserStopped) {
  EXPECT_EQ(parse_error(" \n"), "f.json: is empty");
  EXPECT_EQ(parse_error("[1]"), "f.json: must hold one JSON object");
  EXPECT_EQ(parse_error(R"({"a": 1, "a": 2})"), "f.json: a: duplicate key");
  EXPECT_EQ(parse_error(R"({"t": {"c": [1, 2, 3], "c": 0}})"), "f.json: t.c: duplicate key");
  EXPECT_EQ(parse_error(R"({"t": {"c": [1, tru]}})").rfind("f.json: t.c[1]: malformed JSON: ", 0),
            0u);
}

TEST(JsonFields, ByteOrderMarkIsSkipped) {
  EXPECT_EQ(io::JsonFields::parse_text("\xEF\xBB\xBF{\"a\": 2.5}", "f.json")["a"], 2.5);
}

TEST(JsonFields, FieldsAreCheckedByPath) {
  const nlohmann::json j = io::JsonFields::parse_text(
      R"({"m": -1.5, "n": 3.5, "k": 2.5, "s": 1, "v": [1, 2], "o": {"x": "a"}, "p": [{"y": 0}]})",
      "f.json");
  const io::JsonFields f(j, "f.json", "");
  EXPECT_EQ(test::input_error_of([&] { f.positive("m"); }),
            "f.json: m: must be positive (got -1.5)");
  EXPECT_EQ(test::input_error_of([&] { f.non_negative("m"); }),
            "f.json: m: must not be negative (got -1.5)");
  EXPECT_EQ(test::input_error_of([&] { f.in_range("n", 0.5, 3.25); }),
            "f.json: n: must be from 0.5 to 3.25 (got 3.5)");
  EXPECT_EQ(f.in_range("n", 0, 3.5), 3.5);
  EXPECT_EQ(test::input_error_of([&] { f.count("k", 0, 9); }), "f.json: k: must be an integer");
  EXPECT_EQ(test::input_error_of([&] { f.count("k", 0, 2); }),
            "f.json: k: must be from 0 to 2 (got 2.5)");  // out of range before a fraction
  EXPECT_EQ(test::input_error_of([&] { f.text("s"); }), "f.json: s: must be a string");
  EXPECT_EQ(test::input_error_of([&] { f.vector("v", 3); }),
            "f.json: v: must be an array of 3 numbers");
  EXPECT_EQ(f.vector("v", 2), Eigen::Vector2d(1, 2));
  EXPECT_EQ(test::input_error_of([&] { f.child("o").number("x"); }),
            "f.json: o.x: must be a number");
  EXPECT_EQ(test::input_error_of([&] { f.element("p", 0).text("y"); }),
            "f.json: p[0].y: must be a string");
  EXPECT_EQ(test::input_error_of([&] { f.number("q"); }), "f.json: q: missing");
  EXPECT_EQ(f.number_or("q", 7.0), 7.0);
}

TEST(JsonFields, KeysNothingReadAreRefused) {
  const nlohmann::json j = io::JsonFields::parse_text(R"({"a": 1, "b": 2})", "f.json");
  const io::JsonFields f(j, "f.json", "");
  f.number("a");
  EXPECT_EQ(test::input_error_of([&] { f.reject_unknown(); }), "f.json: b: unknown key");
  f.number("b");
  EXPECT_NO_THROW(f.reject_unknown());
}

}  // namespace
}  // namespace biped9
