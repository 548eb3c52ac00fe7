// gzip files (RFC 1952) through libdeflate: the report's CSV files, which shrink to about 38 % of
// their text (docs/report.md, Speed). Any gzip reader reads them (zlib, `gunzip`, pandas).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace biped9::report {

// `text` as a gzip file: one deflate stream at libdeflate level 6, the header's time 0 and no file
// name, so the same text gives the same bytes. Throws std::runtime_error naming libdeflate's error.
std::vector<std::uint8_t> gzip(const std::string& text);

}  // namespace biped9::report
