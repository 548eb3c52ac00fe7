// Reading a biped9 report folder in the CLI tests: summary.json, the testcases of junit.xml,
// and the relative links of index.html.
#pragma once

#include <filesystem>
#include <map>
#include <regex>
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

// One <testcase> of junit.xml: its suite, name and verdict ("fail" with a <failure>, "n/a"
// with <skipped>, else "pass").
struct JUnitCase {
  std::string suite, classname, name, verdict, message;
};
inline std::vector<JUnitCase> read_junit(const std::filesystem::path& report) {
  const std::string xml = slurp(report / "junit.xml");
  std::vector<JUnitCase> out;
  const std::regex suite_re("<testsuite name=\"([^\"]*)\"");
  const std::regex case_re(
      "<testcase classname=\"([^\"]*)\" name=\"([^\"]*)\">([\\s\\S]*?)</testcase>");
  const std::regex failure_re("<failure message=\"([^\"]*)\"");
  std::string suite;
  std::size_t pos = 0;
  while (pos < xml.size()) {
    std::smatch s, c;
    const std::string rest = xml.substr(pos);
    const bool has_suite = std::regex_search(rest, s, suite_re);
    const bool has_case = std::regex_search(rest, c, case_re);
    if (!has_case) break;
    if (has_suite && s.position(0) < c.position(0)) suite = unescape_markup(s[1]);
    JUnitCase k{suite, unescape_markup(c[1]), unescape_markup(c[2]), "pass", ""};
    const std::string body = c[3];
    std::smatch f;
    if (std::regex_search(body, f, failure_re)) {
      k.verdict = "fail";
      k.message = unescape_markup(f[1]);
    } else if (body.find("<skipped") != std::string::npos) {
      k.verdict = "n/a";
    }
    out.push_back(k);
    pos += static_cast<std::size_t>(c.position(0) + c.length(0));
  }
  return out;
}

// The src="…" and href="…" of index.html.
inline std::vector<std::string> page_links(const std::filesystem::path& report) {
  const std::string html = slurp(report / "index.html");
  std::vector<std::string> out;
  const std::regex link_re("(?:src|href)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link_re);
       it != std::sregex_iterator(); ++it)
    out.push_back(unescape_markup((*it)[1]));
  return out;
}

}  // namespace biped9::test
