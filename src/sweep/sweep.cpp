#include "sweep/sweep.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "io/cancelled.hpp"
#include "io/input_error.hpp"
#include "io/output_folder.hpp"
#include "report/report.hpp"
#include "sim/robot_file.hpp"
#include "sweep/rows.hpp"
#include "sweep/spec.hpp"

namespace biped9::sweep {
namespace {

namespace fs = std::filesystem;

// TEMP/FILE, named SHOWN/FILE in messages.
void write_json(const fs::path& temp, const std::string& shown, const std::string& file,
                const nlohmann::json& j) {
  std::ofstream out(temp / file, std::ios::binary);
  out << j.dump(2) << "\n";
  if (!out.flush()) throw std::runtime_error(shown + "/" + file + ": cannot be written");
}

// Variants taken by worker threads in id order, their rows handed back to the writer.
class RowQueue {
 public:
  RowQueue(std::size_t first, std::size_t end, std::size_t window)
      : next_take_(first), next_write_(first), end_(end), window_(window) {}

  // The next id to run, or false when there is none (or the sweep stopped).
  bool take(std::size_t& id) {
    std::unique_lock lock(mutex_);
    taken_.wait(lock,
                [&] { return stop_ || next_take_ >= end_ || next_take_ < next_write_ + window_; });
    if (stop_ || next_take_ >= end_) return false;
    id = next_take_++;
    return true;
  }
  void put(std::size_t id, std::string line, bool failed) {
    std::lock_guard lock(mutex_);
    ready_[id] = {std::move(line), failed};
    written_.notify_all();
  }
  void fail(std::exception_ptr e) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = e;
    stop_ = true;
    taken_.notify_all();
    written_.notify_all();
  }
  void stop() {
    std::lock_guard lock(mutex_);
    stop_ = true;
    taken_.notify_all();
  }
  // Writes the rows ready in id order to OUT; false once every row is written or on an error.
  template <class Progress>
  bool drain(std::ostream& out, Progress&& progress) {
    std::unique_lock lock(mutex_);
    written_.wait_for(lock, std::chrono::milliseconds(100),
                      [&] { return error_ || ready_.count(next_write_); });
    if (error_) return false;
    for (auto it = ready_.find(next_write_); it != ready_.end(); it = ready_.find(next_write_)) {
      out << it->second.first << '\n';
      failed_ += it->second.second;
      ready_.erase(it);
      ++next_write_;
      progress(failed_);
    }
    taken_.notify_all();
    return next_write_ < end_;
  }
  std::size_t written() const { return next_write_; }
  std::exception_ptr error() const { return error_; }

 private:
  std::mutex mutex_;
  std::condition_variable taken_, written_;
  std::map<std::size_t, std::pair<std::string, bool>> ready_;
  std::size_t next_take_, next_write_, end_, window_, failed_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

// The temporary folder being written and the folder it becomes, as messages name it.
struct Folder {
  fs::path temp;
  std::string shown;
};

// V's scenario.json and robot.json into the folder TO (made when absent), SHOWN in messages.
void write_variant_files(const Variant& v, const fs::path& to, const std::string& shown) {
  std::error_code ec;
  fs::create_directory(to, ec);
  if (ec) throw std::runtime_error(shown + ": cannot be made: " + ec.message());
  write_json(to, shown, "scenario.json", v.scenario);
  write_json(to, shown, "robot.json", v.robot);
}

// Variant ID run: its row, and its files in variants/ID/ unless it passed (or FOLDERS is all).
std::pair<std::string, bool> run_one(const Sweep& sweep, std::size_t id, const SweepOptions& o,
                                     const Folder& folder) {
  const Variant v = make_variant(sweep, id);
  const VariantFiles files = variant_files(sweep.name, id);
  const Outcome out = run_variant(v, o.box2d, files);
  const bool failed = out.verdict != Verdict::pass;
  if (failed || o.folders == VariantFolders::all)
    write_variant_files(v, folder.temp / files.dir, folder.shown + "/" + files.dir);
  return {row_line(v, out, o.box2d), failed};
}

// A worker thread: takes the next variant, runs it, hands its row back, until none is left;
// an exception stops the sweep.
void work(const Sweep& sweep, const SweepOptions& o, const Folder& folder, RowQueue& queue) {
  try {
    for (std::size_t id; queue.take(id);) {
      auto [line, failed] = run_one(sweep, id, o, folder);
      queue.put(id, std::move(line), failed);
    }
  } catch (...) {
    queue.fail(std::current_exception());
  }
}

// Writes the rows to RUNS in id order as the workers finish them, until every row is written
// (true) or the sweep is cancelled (false).
bool write_in_order(const Shard& shard, const SweepOptions& o, RowQueue& queue,
                    std::ostream& runs) {
  const auto progress = [&](std::size_t failed) {
    if (o.progress) o.progress(queue.written() - shard.first, shard.end - shard.first, failed);
  };
  while (shard.first < shard.end && queue.drain(runs, progress))
    if (o.cancel && *o.cancel) return false;
  return true;
}

// The shard's rows into RUNS, its variants' files into the folder, on o.jobs threads.
void run_rows(const Sweep& sweep, const Shard& shard, const SweepOptions& o, const Folder& folder,
              std::ostream& runs) {
  const unsigned jobs = std::max(1u, o.jobs);
  RowQueue queue(shard.first, shard.end, 4 * std::size_t(jobs));
  std::vector<std::thread> workers;
  for (unsigned k = 0; k < jobs; ++k)
    workers.emplace_back(work, std::cref(sweep), std::cref(o), std::cref(folder), std::ref(queue));
  const bool complete = write_in_order(shard, o, queue, runs);
  queue.stop();
  for (std::thread& w : workers) w.join();
  if (queue.error()) std::rethrow_exception(queue.error());
  if (!complete) throw Cancelled();
}

// The folder's name: OUT, else sweeps/NAME (a shard's sweeps/NAME.shard-K-of-N).
std::string folder_of(const Sweep& sweep, const SweepOptions& o) {
  if (!o.out.empty()) return o.out;
  if (o.shard_count == 1) return "sweeps/" + sweep.name;
  return "sweeps/" + sweep.name + ".shard-" + std::to_string(o.shard_index) + "-of-" +
         std::to_string(o.shard_count);
}

}  // namespace

std::string write_variant(const std::string& file, std::size_t id, const std::string& out,
                          const std::atomic<bool>* cancel) {
  const Sweep sweep = load_sweep(file);
  if (id >= sweep.variants())
    throw InputError("--variant: " + std::to_string(id) + " is not a variant of " + file +
                     " (its ids are 0 to " + std::to_string(sweep.variants() - 1) + ")");
  const std::string folder =
      out.empty() ? "sweeps/" + sweep.name + ".variant-" + std::to_string(id) : out;
  io::OutputFolder dir(folder, io::OutputKind::variant, "out",
                       {sweep.inputs.begin(), sweep.inputs.end()});
  write_variant_files(make_variant(sweep, id), dir.temp(), folder);
  stop_if_cancelled(cancel);
  dir.commit();
  return dir.dir().string();
}

SweepOutcome run_sweep(const SweepOptions& o) {
  const Sweep sweep = load_sweep(o.file);
  if (o.shard_count < 1 || o.shard_index < 1 || o.shard_index > o.shard_count)
    throw InputError("shard: K/N needs 1 <= K <= N");
  const Shard shard = shard_of(o.shard_index, o.shard_count, sweep.variants());
  const std::string out = folder_of(sweep, o);
  SweepInfo info{sweep.name,
                 sweep.definition,
                 {{"scenario", sweep.scenario}, {"robot", sim::robot_to_json(sweep.robot)}},
                 o.box2d,
                 o.folders,
                 sweep.variants(),
                 std::nullopt,
                 report::report_date()};
  if (o.shard_count > 1) info.shard = shard;
  io::OutputFolder dir(out, io::OutputKind::sweep, "out",
                       {sweep.inputs.begin(), sweep.inputs.end()});
  fs::create_directory(dir.temp() / "variants");
  {
    std::ofstream runs(dir.temp() / "runs.csv", std::ios::binary);
    std::vector<std::string> paths;
    for (const VariedField& f : sweep.fields) paths.push_back(f.path);
    runs << header_line(paths, o.box2d) << '\n';
    run_rows(sweep, shard, o, Folder{dir.temp(), out}, runs);
    if (!runs.flush()) throw std::runtime_error(out + "/runs.csv: cannot be written");
  }
  const Verdicts verdicts = write_outputs(dir.temp(), out, info, o.reproduce);
  stop_if_cancelled(o.cancel);
  dir.commit();
  return {verdicts, dir.dir().string()};
}

}  // namespace biped9::sweep
