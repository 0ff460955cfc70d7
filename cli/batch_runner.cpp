// Executing a batch (batch_runner.h, docs/batch.md).
#include "batch_runner.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#ifdef DCV_HAVE_MPI
#include <mpi.h>
#endif

#include "atomic_file.h"
#include "batch_results_json.h"
#include "cli_common.h"
#include "dcv/engine/explored/explored_set.h"
#include "dcv/integrators/run_exploration.h"
#include "dcv/maps/input_error.h"
#include "dcv/maps/map_io.h"
#include "dcv/maps/ring.h"
#include "trace_json.h"

namespace dcv::cli {
namespace {

/// A map with its indices, built once per worker thread and map file.
struct LoadedMap {
  explicit LoadedMap(PolygonMap m) : map(std::move(m)), indices(map), area(free_area(map)) {}
  PolygonMap map;
  MapIndices indices;
  double area;
};

const LoadedMap& worker_map(const std::string& path) {
  thread_local std::map<std::string, std::unique_ptr<LoadedMap>> maps;
  std::unique_ptr<LoadedMap>& m = maps[path];
  if (!m) m = std::make_unique<LoadedMap>(load_map(path));
  return *m;
}

std::filesystem::path traces_directory(const std::string& out) {
  return std::filesystem::path(out + ".traces");
}

/// The results file: lines appended and flushed to disk one run at a time.
class ResultsFile {
 public:
  ResultsFile(const std::string& path, const std::string& batch_id, bool resume) : path_(path) {
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    if (exists && std::filesystem::file_size(path, ec) > 0) {
      if (!resume) {
        throw InputError(path, "", "exists: give --resume to continue this batch, or another --out");
      }
      read_done(batch_id);
    }
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path, "", std::string("cannot write the results file: ") + std::strerror(errno));
  }
  ~ResultsFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  const std::set<std::size_t>& done() const { return done_; }

  /// Appends one line and waits until it is on disk.
  void append(const std::string& line) {
    const std::string text = line + "\n";
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw std::runtime_error(path_ + ": cannot append a result: " + std::strerror(errno));
      written += static_cast<std::size_t>(n);
    }
    ::fsync(fd_);
  }

 private:
  /// The runs already recorded; a last line without its newline (the batch was killed while
  /// writing it) is cut off, and that run is repeated.
  void read_done(const std::string& batch_id) {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const std::size_t complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (complete < text.size()) {
      std::filesystem::resize_file(path_, complete);
      std::cerr << path_ << ": note: removed an incomplete last line (a run interrupted while "
                           "being written); it is run again\n";
    }
    std::istringstream lines(text.substr(0, complete));
    std::string line;
    std::size_t number = 0;
    while (std::getline(lines, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const std::string where = path_ + ":" + std::to_string(number);
      const BatchRunResult r = parse_result_line(line, where);
      if (r.batch != batch_id) {
        throw InputError(where, "batch", "holds a run of batch " + r.batch + ", not of " + batch_id +
                                             " (the batch file changed?): use another --out");
      }
      done_.insert(r.index);
    }
  }

  std::string path_;
  int fd_ = -1;
  std::set<std::size_t> done_;
};

/// Runs done, failed, rate, ETA: a bar redrawn in place on a terminal, plain lines otherwise.
class Progress {
 public:
  explicit Progress(std::size_t total)
      : total_(total), begin_(std::chrono::steady_clock::now()), tty_(::isatty(STDERR_FILENO) != 0) {}
  void record(bool failed) {
    ++done_;
    failed_ += failed;
    const bool last = done_ == total_;
    const std::size_t every = std::max<std::size_t>(1, total_ / 100);
    if (!tty_ && !last && done_ % every != 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
    const double rate = elapsed > 0 ? 60.0 * static_cast<double>(done_) / elapsed : 0.0;
    const double eta = done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    char text[160];
    std::snprintf(text, sizeof text, "%zu/%zu runs done, %zu failed, %.1f runs/min, ETA %.0f s", done_,
                  total_, failed_, rate, eta);
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
      std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << text
                << (last ? "\n" : "") << std::flush;
    } else {
      std::cerr << "batch: " << text << "\n";
    }
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point begin_;
  bool tty_;
};

std::size_t robot_count(const RunConfig& c) {
  return c.robots ? static_cast<std::size_t>(*c.robots) : c.start.size();
}

/// The runs of the shard not yet recorded, ascending.
std::vector<std::size_t> pending_runs(const BatchSpec& spec, const BatchOptions& options,
                                      const std::set<std::size_t>& done, BatchSummary& summary) {
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < spec.total_runs(); ++k) {
    if (!in_shard(k, options.shard)) continue;
    ++summary.planned;
    if (done.count(k)) {
      ++summary.skipped;
      continue;
    }
    pending.push_back(k);
  }
  return pending;
}

/// Loads every map once before anything runs: a bad map is bad input (exit 2), not a
/// failed run per combination.
void check_maps(const BatchSpec& spec) {
  std::set<std::string> seen;
  for (const BatchCombination& c : spec.combinations) {
    if (!seen.insert(c.config.map).second) continue;
    const PolygonMap map = load_map(c.config.map);
    if (const std::string why = explored_set_limit_violation(map); !why.empty()) {
      throw InputError(c.config.map, "", "cannot be explored: " + why);
    }
  }
}

void run_local(const BatchSpec& spec, const BatchOptions& options, const std::vector<std::size_t>& pending,
               ResultsFile& results, BatchSummary& summary) {
  Progress progress(pending.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    while (true) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= pending.size()) return;
      const BatchRunResult r = run_batch_member(spec, pending[slot], options.out);
      const std::lock_guard<std::mutex> lock(mutex);
      try {
        results.append(result_line(r));
      } catch (...) {
        if (!error) error = std::current_exception();
        next = pending.size();
        return;
      }
      ++summary.done;
      summary.failed += r.status == "failed";
      progress.record(r.status == "failed");
    }
  };
  const std::size_t threads = std::max<std::size_t>(1, std::min(options.jobs, pending.size()));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

#ifdef DCV_HAVE_MPI
// MPI mode: rank 0 hands out run indices one at a time (dynamic load balancing) and writes
// every result; ranks 1..P−1 run them. Messages: a worker sends kTagResult with a results
// line (empty for its first request); rank 0 answers kTagWork with the next index, or
// kTagStop.
constexpr int kTagResult = 1;
constexpr int kTagWork = 2;
constexpr int kTagStop = 3;

struct MpiSession {
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
  int rank = 0;
  int size = 1;
};

void mpi_worker(const BatchSpec& spec, const BatchOptions& options) {
  std::string line;
  while (true) {
    MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
    unsigned long long k = 0;
    MPI_Status status;
    MPI_Recv(&k, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) return;
    line = result_line(run_batch_member(spec, static_cast<std::size_t>(k), options.out));
  }
}

void mpi_coordinator(const std::vector<std::size_t>& pending, int size, ResultsFile& results,
                     BatchSummary& summary) {
  Progress progress(pending.size());
  std::size_t next = 0;
  int stopped = 0;
  while (stopped < size - 1) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &status);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string line(static_cast<std::size_t>(length), '\0');
    MPI_Recv(line.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (!line.empty()) {
      results.append(line);
      const bool failed = line.find("\"status\":\"failed\"") != std::string::npos;
      ++summary.done;
      summary.failed += failed;
      progress.record(failed);
    }
    if (next < pending.size()) {
      const unsigned long long k = pending[next++];
      MPI_Send(&k, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    } else {
      const unsigned long long none = 0;
      MPI_Send(&none, 1, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
      ++stopped;
    }
  }
}
#endif

}  // namespace

BatchRunResult run_batch_member(const BatchSpec& spec, std::size_t k, const std::string& out) {
  const BatchRunIndex at = batch_run_index(k, spec.runs);
  const BatchCombination& combination = spec.combinations.at(at.combination);
  RunConfig config = combination.config;
  config.seed = batch_run_seed(spec.seed, at.replicate);
  BatchRunResult r;
  r.batch = spec.id;
  r.index = k;
  r.replicate = at.replicate;
  r.seed = config.seed;
  r.params = combination.params;
  r.sample_spacing = config.sample_spacing;
  const auto begin = std::chrono::steady_clock::now();
  try {
    const LoadedMap& m = worker_map(config.map);
    // (5.4)/(5.5): |Q| / (N·2·r·v), the time a team would need sweeping disjoint strips.
    r.time_optimal = m.area / (static_cast<double>(robot_count(config)) * 2.0 * config.sensing_range * config.speed);
    const std::vector<Vec2> starts = start_positions(config, m.indices, "batch run " + std::to_string(k));
    const ExplorationResult result = run_exploration(config, m.indices, starts);
    const Trace& tr = result.trace;
    r.status = to_string(tr.status);
    r.message = tr.status_message;
    r.milestones = tr.milestones;
    r.final_time = tr.final_time;
    r.mapping_updates = tr.solver.mapping_updates;
    for (const TraceSample& s : tr.samples) {
      r.explored.push_back(s.explored_fraction);
      r.unemployment.push_back(s.unemployment);
    }
    if (spec.keep == BatchKeep::kTrace) {
      const std::filesystem::path dir = traces_directory(out);
      std::filesystem::create_directories(dir);
      const std::string name = "run_" + std::to_string(k) + ".json";
      write_file_atomically(dir / name, json_text(trace_to_json(config, m.map, tr), 1) + "\n");
      r.trace = (std::filesystem::path(dir.filename()) / name).string();
    }
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = e.what();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return r;
}

BatchSummary run_batch(const BatchSpec& spec, const BatchOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  BatchSummary summary;
  check_maps(spec);
  if (options.mpi) {
#ifdef DCV_HAVE_MPI
    MpiSession mpi;
    if (mpi.size > 1) {
      if (mpi.rank != 0) {
        mpi_worker(spec, options);
        summary.coordinator = false;
        return summary;
      }
      ResultsFile results(options.out, spec.id, options.resume);
      const std::vector<std::size_t> pending = pending_runs(spec, options, results.done(), summary);
      mpi_coordinator(pending, mpi.size, results, summary);
      summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
      return summary;
    }
    // A single rank runs the batch on its threads.
#else
    throw InputError("command line", "--mpi", "this build has no MPI (install libopenmpi-dev and rebuild)");
#endif
  }
  ResultsFile results(options.out, spec.id, options.resume);
  const std::vector<std::size_t> pending = pending_runs(spec, options, results.done(), summary);
  run_local(spec, options, pending, results, summary);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return summary;
}

std::size_t merge_batch_results(const std::vector<std::string>& inputs, const std::string& out) {
  std::map<std::size_t, std::string> lines;
  std::map<std::size_t, std::string> origin;
  std::string batch;
  for (const std::string& file : inputs) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open the results file");
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const std::string where = file + ":" + std::to_string(number);
      const BatchRunResult r = parse_result_line(line, where);
      if (batch.empty()) batch = r.batch;
      if (r.batch != batch) {
        throw InputError(where, "batch", "is batch " + r.batch + ", the first file's runs are of batch " + batch);
      }
      if (!lines.emplace(r.index, line).second) {
        throw InputError(where, "index", "run " + std::to_string(r.index) + " is also in " + origin[r.index]);
      }
      origin[r.index] = where;
    }
  }
  std::string text;
  for (const auto& [index, line] : lines) text += line + "\n";
  write_file_atomically(out, text);
  return lines.size();
}

}  // namespace dcv::cli
