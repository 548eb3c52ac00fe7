// biped9 sweep and biped9 merge (docs/sweep.md): a sweep file's variants (or one shard
// of them) run on JOBS threads into a folder written whole or not at all (io::OutputFolder):
// runs.csv streamed in id order as the variants finish (at most a window of rows held), the
// files of the variants that did not pass (or of all, on request: a variant is defined by the
// sweep file and its id, so `write_variant` writes any variant's files alone), then
// summary.json, junit.xml and index.html from runs.csv. The bytes do not
// depend on the number of threads; merge of every shard's folder gives the unsharded bytes.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sweep/outputs.hpp"

namespace biped9::sweep {

constexpr unsigned kMaxJobs = 1024;  // threads at once

struct SweepOptions {
  std::string file;   // the sweep file
  std::string out;    // the folder; empty: sweeps/NAME (a shard: sweeps/NAME.shard-K-of-N)
  unsigned jobs = 1;  // threads, at least 1
  std::size_t shard_index = 1, shard_count = 1;     // 1 ≤ index ≤ count
  bool box2d = false;                               // compare every variant with the Box2D ragdoll
  VariantFolders folders = VariantFolders::failed;  // whose variants/ID/ is written
  ReproduceCommand reproduce;                       // a failed variant's command line
  // Called on the calling thread after each row is written: rows written, rows due, failed.
  std::function<void(std::size_t, std::size_t, std::size_t)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set to stop early: Cancelled, nothing written
};

struct SweepOutcome {
  Verdicts verdicts;
  std::string dir;
};

SweepOutcome run_sweep(const SweepOptions& options);

// Writes variant ID's scenario.json and robot.json of the sweep FILE into the folder OUT (the
// bytes the sweep writes in variants/ID/; default sweeps/NAME.variant-ID), replaced whole; OUT
// must be absent, empty or a variant's folder (those two files alone) and hold no input.
// Returns the folder; Cancelled, nothing written, once *CANCEL is set.
std::string write_variant(const std::string& file, std::size_t id, const std::string& out,
                          const std::atomic<bool>* cancel = nullptr);

// Merges the folders of every shard of one sweep (any order) into OUT; throws InputError naming
// the folder for one that is not a shard of the same sweep, a shard given twice, one missing,
// an incomplete runs.csv, or a variant's folder missing (each row that did not pass has one,
// every row when the sweep wrote all), incomplete or not one its rows call for; Cancelled,
// nothing written, once *CANCEL is set (checked per row). REPRODUCE formats a failed variant's
// command line.
SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out,
                          const ReproduceCommand& reproduce,
                          const std::atomic<bool>* cancel = nullptr);

}  // namespace biped9::sweep
