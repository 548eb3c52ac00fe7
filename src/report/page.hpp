// index.html: the verdict at the top (failed checks listed first), the robot, the build and the
// date; then a section per scenario (failed scenarios first) with its animation player, plots,
// checks, phase transitions, data files and Box2D comparison; the baseline comparison when
// there is one. Inline CSS and JS, relative links only.
#pragma once

#include <string>

#include "report/results.hpp"

namespace biped9::report {

std::string index_html(const ReportData& report);

}  // namespace biped9::report
