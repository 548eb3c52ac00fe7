// libdeflate's gzip wrapper (RFC 1952): a header with time 0, no file name and the operating-system
// byte 255 (unknown), one deflate stream of the whole text, CRC-32 and length; the same text gives
// the same bytes. Level 6, measured on the default report's 16 CSV files (44.0 MB of text, one
// core, the same process alternated three times): 37.8 % of the text in 0.86–1.11 s, where zlib
// level 4 gave 41.8 % in 0.85–1.15 s; libdeflate level 4 39.5 % in 0.62 s, level 8 37.4 % in
// 1.6–1.9 s, level 10 36.0 % in 2.8 s, level 12 35.9 % in 4.5 s.
#include "report/gzip.hpp"

#include <libdeflate.h>

#include <memory>
#include <stdexcept>

namespace biped9::report {

std::vector<std::uint8_t> gzip(const std::string& text) {
  constexpr int kLevel = 6;  // libdeflate's levels: 1 fastest … 12 smallest
  const std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
      libdeflate_alloc_compressor(kLevel), &libdeflate_free_compressor);
  if (!compressor) throw std::runtime_error("libdeflate: cannot start a compressor");
  std::vector<std::uint8_t> out(libdeflate_gzip_compress_bound(compressor.get(), text.size()));
  const std::size_t size =
      libdeflate_gzip_compress(compressor.get(), text.data(), text.size(), out.data(), out.size());
  if (size == 0) throw std::runtime_error("libdeflate: the compressed text exceeds its bound");
  out.resize(size);
  return out;
}

}  // namespace biped9::report
