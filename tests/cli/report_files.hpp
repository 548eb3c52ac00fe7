// Reading a biped9 report folder in the CLI tests: summary.json, the testcases of junit.xml,
// and the relative links of index.html.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace biped9::test {

inline nlohmann::json read_summary(const std::filesystem::path& report) {
  return nlohmann::json::parse(slurp(report / "summary.json"));
}

// The five entities of escape_markup back to characters.
inline std::string unescape_markup(std::string s) {
  for (const auto& [entity, ch] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t p = 0; (p = s.find(entity, p)) != std::string::npos; p += ch.size())
      s.replace(p, entity.size(), ch);
  }
  return s;
}

// The value of the attribute ` name="…"` in the markup tag (still escaped), "" if absent.
inline std::string attribute_of(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

// One <testcase> of junit.xml: its suite, name and verdict ("fail" with a <failure>, "n/a"
// with <skipped>, else "pass").
struct JUnitCase {
  std::string suite, classname, name, verdict, message;
};
inline std::vector<JUnitCase> read_junit(const std::filesystem::path& report) {
  const std::string xml = slurp(report / "junit.xml");
  std::vector<JUnitCase> out;
  std::string suite;
  // Tag by tag: a <testsuite> names the suite of the <testcase ...>…</testcase> after it.
  for (std::size_t pos = xml.find('<'); pos != std::string::npos; pos = xml.find('<', pos + 1)) {
    const std::size_t tag_end = xml.find('>', pos);
    if (tag_end == std::string::npos) break;
    const std::string tag = xml.substr(pos, tag_end - pos);
    if (tag.rfind("<testsuite ", 0) == 0) {
      suite = unescape_markup(attribute_of(tag, "name"));
    } else if (tag.rfind("<testcase ", 0) == 0) {
      const std::size_t close = xml.find("</testcase>", tag_end);
      if (close == std::string::npos) break;
      const std::string body = xml.substr(tag_end + 1, close - tag_end - 1);
      JUnitCase k{suite, unescape_markup(attribute_of(tag, "classname")),
                  unescape_markup(attribute_of(tag, "name")), "pass", ""};
      const std::size_t failure = body.find("<failure ");
      if (failure != std::string::npos) {
        k.verdict = "fail";
        k.message = unescape_markup(attribute_of(body.substr(failure), "message"));
      } else if (body.find("<skipped") != std::string::npos) {
        k.verdict = "n/a";
      }
      out.push_back(k);
      pos = close;
    }
  }
  return out;
}

// The src="…" and href="…" of index.html.
inline std::vector<std::string> page_links(const std::filesystem::path& report) {
  const std::string html = slurp(report / "index.html");
  std::vector<std::string> out;
  for (std::size_t pos = html.find("=\""); pos != std::string::npos;
       pos = html.find("=\"", pos + 1)) {
    const bool link = (pos >= 3 && html.compare(pos - 3, 3, "src") == 0) ||
                      (pos >= 4 && html.compare(pos - 4, 4, "href") == 0);
    if (!link) continue;
    const std::size_t begin = pos + 2, end = html.find('"', begin);
    if (end == std::string::npos) break;
    out.push_back(unescape_markup(html.substr(begin, end - begin)));
    pos = end;
  }
  return out;
}

}  // namespace biped9::test
