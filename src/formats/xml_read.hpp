// What the MJCF and URDF readers share: a file's text (or the refusal naming it), its XML parsed
// by tinyxml2 (a malformed file refused with the line), and an element's attributes read as
// numbers. Every error is InputError "FILE: line N: <ELEMENT NAME>: reason".
#pragma once

#include <string>
#include <vector>

#include <tinyxml2.h>

#include "model/robot.hpp"

namespace biped9::formats {

std::string read_text(const std::string& file);
void parse_xml(const std::string& text, const std::string& file, tinyxml2::XMLDocument& doc);

// The element for messages: "line 12: <joint 'q2'>" ("<joint>" without a name).
std::string element_text(const tinyxml2::XMLElement& e);
[[noreturn]] void fail_at(const std::string& file, const tinyxml2::XMLElement& e,
                          const std::string& reason);

// Attribute NAME of E as COUNT finite numbers separated by spaces; FALLBACK when it is absent.
std::vector<double> numbers(const std::string& file, const tinyxml2::XMLElement& e,
                            const char* name, const std::vector<double>& fallback);
double number(const std::string& file, const tinyxml2::XMLElement& e, const char* name,
              double fallback);
// A point of the plane: attribute NAME as "x y z", z = 0 required (FALLBACK when absent: 0 0 0).
model::Vector2 plane_point(const std::string& file, const tinyxml2::XMLElement& e,
                           const char* name);

}  // namespace biped9::formats
