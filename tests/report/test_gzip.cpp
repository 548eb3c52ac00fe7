// The report's gzip files (RFC 1952): zlib's inflate (another implementation) gives the text back
// byte for byte, with the header's fixed fields (time 0, no name, OS unknown: the same text, the
// same bytes from any build) and a trailer of the text's CRC-32 and length; libdeflate's deflate
// stream of a run's CSV is smaller than zlib's at its best level (9), which is why the report uses
// it.
#include <gtest/gtest.h>
#include <zlib.h>

#include "report/gzip.hpp"
#include "sim/run.hpp"
#include "support/image_files.hpp"

namespace biped9::report {
namespace {

// RFC 1952: the header (magic, method, flags, time, extra flags, OS) and the trailer.
constexpr std::size_t kHeaderBytes = 10, kTrailerBytes = 8;
// zlib's wrapper around a deflate stream (compress2): a 2-byte header and the Adler-32.
constexpr std::size_t kZlibWrapperBytes = 2 + 4;

const std::string& step_csv() {
  static const std::string text =
      sim::csv_text(sim::run_scenario(sim::find_scenario("step"), model::Robot::table2()));
  return text;
}

std::uint32_t little_endian_u32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return bytes[at] | bytes[at + 1] << 8 | bytes[at + 2] << 16 |
         static_cast<std::uint32_t>(bytes[at + 3]) << 24;
}

std::string as_string(const std::vector<std::uint8_t>& bytes) {
  return {bytes.begin(), bytes.end()};
}

TEST(Gzip, ZlibInflatesARunsCsvBackByteForByte) {
  const std::string& text = step_csv();
  ASSERT_GT(text.size(), 100000u);
  const std::vector<std::uint8_t> gz = gzip(text);
  EXPECT_EQ(test::gunzip(as_string(gz)), text);
  EXPECT_EQ(gzip(text), gz);  // the same text, the same bytes
}

TEST(Gzip, HeaderHasNoTimeNorNameAndTrailerTheTextsCrcAndLength) {
  const std::string& text = step_csv();
  const std::vector<std::uint8_t> gz = gzip(text);
  ASSERT_GT(gz.size(), kHeaderBytes + kTrailerBytes);
  EXPECT_EQ(gz[0], 0x1f);
  EXPECT_EQ(gz[1], 0x8b);
  EXPECT_EQ(gz[2], 8);                      // deflate
  EXPECT_EQ(gz[3], 0);                      // no name, comment, extra field or header CRC
  EXPECT_EQ(little_endian_u32(gz, 4), 0u);  // no time
  EXPECT_EQ(gz[9], 0xff);                   // the OS "unknown": the same bytes from any build
  const std::size_t end = gz.size() - kTrailerBytes;
  const auto* data = reinterpret_cast<const Bytef*>(text.data());
  EXPECT_EQ(little_endian_u32(gz, end), crc32(0, data, static_cast<uInt>(text.size())));
  EXPECT_EQ(little_endian_u32(gz, end + 4), static_cast<std::uint32_t>(text.size()));
}

TEST(Gzip, ItsDeflateStreamIsSmallerThanZlibsAtLevel9) {
  const std::string& text = step_csv();
  uLongf zlib_size = compressBound(static_cast<uLong>(text.size()));
  std::vector<Bytef> zlib_out(zlib_size);
  ASSERT_EQ(compress2(zlib_out.data(), &zlib_size, reinterpret_cast<const Bytef*>(text.data()),
                      static_cast<uLong>(text.size()), Z_BEST_COMPRESSION),
            Z_OK);
  const std::size_t ours = gzip(text).size() - kHeaderBytes - kTrailerBytes;
  EXPECT_LT(ours, zlib_size - kZlibWrapperBytes);
}

}  // namespace
}  // namespace biped9::report
