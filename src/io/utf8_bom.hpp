// Text input files may start with a UTF-8 byte order mark (editors on Windows write one); the
// readers skip it.
#pragma once

#include <string_view>

namespace biped9::io {

// TEXT without a leading UTF-8 byte order mark (EF BB BF).
inline std::string_view without_bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return text.substr(0, kBom.size()) == kBom ? text.substr(kBom.size()) : text;
}

}  // namespace biped9::io
