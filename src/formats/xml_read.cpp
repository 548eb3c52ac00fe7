#include "formats/xml_read.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <boost/locale/encoding_utf.hpp>

#include "formats/body_tree.hpp"
#include "io/input_error.hpp"

namespace biped9::formats {

std::string read_text(const std::string& file) {
  if (std::filesystem::is_directory(file)) throw InputError(file + ": is a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The characters XML 1.0 allows, in UTF-8 (checked by Boost.Locale's conversion, which stops at
// an invalid sequence): none of the C0 controls but tab, line feed and carriage return. tinyxml2
// accepts others; TinyXML 1, which urdfdom parses with, reads past the text's end on some of
// them (found by fuzz_urdf).
void check_characters(const std::string& text, const std::string& file) {
  try {
    boost::locale::conv::utf_to_utf<char>(text, boost::locale::conv::stop);
  } catch (const boost::locale::conv::conversion_error&) {
    throw InputError(file + ": not UTF-8 text");
  }
  const auto bad = std::find_if(text.begin(), text.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r';
  });
  if (bad != text.end())
    throw InputError(file + ": line " + std::to_string(1 + std::count(text.begin(), bad, '\n')) +
                     ": a control character, which XML does not allow");
}

void parse_xml(const std::string& text, const std::string& file, tinyxml2::XMLDocument& doc) {
  check_characters(text, file);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(file + ": line " + std::to_string(doc.ErrorLineNum()) +
                     ": not well-formed XML (" + doc.ErrorName() + ")");
}

std::string element_text(const tinyxml2::XMLElement& e) {
  const char* name = e.Attribute("name");
  return "line " + std::to_string(e.GetLineNum()) + ": <" + e.Name() +
         (name ? std::string(" '") + name + "'" : std::string()) + ">";
}

void fail_at(const std::string& file, const tinyxml2::XMLElement& e, const std::string& reason) {
  throw InputError(file + ": " + element_text(e) + ": " + reason);
}

std::vector<double> numbers(const std::string& file, const tinyxml2::XMLElement& e,
                            const char* name, const std::vector<double>& fallback) {
  const char* text = e.Attribute(name);
  if (!text) return fallback;
  std::vector<double> out;
  const char* end = text + std::char_traits<char>::length(text);
  for (const char* p = text;;) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
    if (p == end) break;
    double x = 0;
    const auto [next, error] = std::from_chars(p, end, x);
    if (error != std::errc() || !std::isfinite(x) ||
        (next < end && *next != ' ' && *next != '\t' && *next != '\n' && *next != '\r'))
      fail_at(file, e, std::string(name) + ": '" + text + "' is not finite numbers");
    out.push_back(x);
    p = next;
  }
  if (out.size() != fallback.size())
    fail_at(file, e,
            std::string(name) + ": '" + text + "' must be " + std::to_string(fallback.size()) +
                " numbers");
  return out;
}

double number(const std::string& file, const tinyxml2::XMLElement& e, const char* name,
              double fallback) {
  return numbers(file, e, name, {fallback})[0];
}

model::Vector2 plane_point(const std::string& file, const tinyxml2::XMLElement& e,
                           const char* name) {
  const std::vector<double> p = numbers(file, e, name, {0.0, 0.0, 0.0});
  if (p[2] != 0.0)
    fail_at(file, e,
            std::string(name) + ": must lie in the plane z = 0, got z = " + number_text(p[2]));
  return {p[0], p[1]};
}

}  // namespace biped9::formats
