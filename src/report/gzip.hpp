// gzip files (RFC 1952) through zlib: the report's CSV files, which shrink to about 43 % of
// their size at zlib level 1 (docs/report.md, Speed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace biped9::report {

// `text` as a gzip file: deflate at zlib level 1, the header's time 0 and no file name, so the
// same text gives the same bytes. Throws std::runtime_error naming zlib's error.
std::vector<std::uint8_t> gzip(const std::string& text);

}  // namespace biped9::report
