// runs.csv rows read back to the same numbers and text that were written; shards partition
// the variants.
#include <gtest/gtest.h>

#include <cmath>

#include "io/input_error.hpp"
#include "support/temp_dir.hpp"
#include "sweep/outputs.hpp"
#include "sweep/rows.hpp"

namespace biped9::sweep {
namespace {

TEST(SweepRows, ReadBackToTheSameNumbersAndCause) {
  Variant v;
  v.id = 17;
  v.values = {0.1 + 0.2, 1e-300, -2.5};
  Outcome o;
  o.verdict = Verdict::fail;
  o.cause = "a \"quoted\", comma\nand line — check";
  o.margins = {1.0 / 3.0, NAN, -1e300, 5e-324, 2.0, 0.0};
  o.box2d = {1, 2, 3, NAN, 5};
  test::TempDir dir;
  const std::string file = dir.file(
      "runs.csv", header_line({"scenario.mu", "robot.gravity", "robot.torso.com[1]"}, true) + "\n" +
                      row_line(v, o, true) + "\n");
  RowReader reader(file);
  EXPECT_EQ(reader.fields(), 3u);
  EXPECT_EQ(reader.metrics(), kMargins + kBox2dMetrics);
  Row row;
  ASSERT_TRUE(reader.next(row));
  EXPECT_EQ(row.id, 17u);
  EXPECT_EQ(row.values, v.values);
  EXPECT_EQ(row.verdict, Verdict::fail);
  EXPECT_EQ(row.cause, "a \"quoted\", comma and line — check");
  for (std::size_t i = 0; i < kMargins; ++i)
    if (std::isnan(o.margins[i]))
      EXPECT_TRUE(std::isnan(row.metrics[i]));
    else
      EXPECT_EQ(row.metrics[i], o.margins[i]) << i;
  EXPECT_EQ(row.metrics[kMargins + 4], 5.0);
  EXPECT_TRUE(std::isnan(row.metrics[kMargins + 3]));
  EXPECT_FALSE(reader.next(row));
}

TEST(SweepRows, AMalformedRowIsRefusedByLine) {
  test::TempDir dir;
  const std::string file = dir.file(
      "runs.csv", header_line({"scenario.mu"}, false) + "\n0,0.5,maybe,,\"\",1,2,3,4,5,6\n");
  RowReader reader(file);
  Row row;
  try {
    reader.next(row);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "runs.csv: line 2: verdict 'maybe' is not pass, fail or refused"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepShards, PartitionTheVariantsInOrder) {
  for (const std::size_t total : {0u, 1u, 7u, 1000u})
    for (const std::size_t n : {1u, 2u, 3u, 8u, 13u}) {
      std::size_t next = 0;
      for (std::size_t k = 1; k <= n; ++k) {
        const Shard s = shard_of(k, n, total);
        EXPECT_EQ(s.first, next);
        EXPECT_LE(s.end - s.first, total / n + 1);
        EXPECT_GE(s.end - s.first, total / n);
        next = s.end;
      }
      EXPECT_EQ(next, total);
    }
}

}  // namespace
}  // namespace biped9::sweep
