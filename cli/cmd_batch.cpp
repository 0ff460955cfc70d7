// `discoverage batch BATCH.json --out RESULTS.jsonl [--jobs J] [--resume] [--shard K/M] [--mpi]`
// and `discoverage batch merge A.jsonl B.jsonl ... --out ALL.jsonl` (docs/batch.md). A run
// that fails is recorded (status "failed") and the batch goes on: exit 0; bad input exit 2.

#include <CLI/CLI.hpp>

#include <charconv>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "batch_file.h"
#include "batch_runner.h"
#include "cli_common.h"
#include "commands.h"
#include "dcv/maps/input_error.h"

namespace dcv::cli {
namespace {

struct BatchFlags {
  std::string batch;
  std::string out;
  std::size_t jobs = 0;  ///< 0: every core
  bool resume = false;
  std::string shard;
  bool mpi = false;
  std::vector<std::string> merge_inputs;
  std::string merge_out;
};

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t k = 0, m = 0;
  const auto whole = [](const std::string& s, std::size_t& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  if (slash == std::string::npos || !whole(text.substr(0, slash), k) || !whole(text.substr(slash + 1), m) ||
      m < 1 || k < 1 || k > m) {
    throw InputError("command line", "--shard", "must be K/M with 1 <= K <= M, got '" + text + "'");
  }
  return {k, m};
}

void run_batch_command(const BatchFlags& f) {
  if (f.batch.empty()) throw InputError("command line", "BATCH", "give a batch file (or `batch merge`)");
  if (f.out.empty()) throw InputError("command line", "--out", "give the results file (JSON lines)");
  const BatchSpec spec = read_batch_file(f.batch);
  BatchOptions options;
  options.batch_path = f.batch;
  options.out = f.out;
  options.jobs = f.jobs > 0 ? f.jobs : std::max(1u, std::thread::hardware_concurrency());
  options.resume = f.resume;
  if (!f.shard.empty()) options.shard = parse_shard(f.shard);
  options.mpi = f.mpi;
  const BatchSummary s = run_batch(spec, options);
  if (!s.coordinator) return;
  const double rate = s.wall_seconds > 0 ? 60.0 * static_cast<double>(s.done) / s.wall_seconds : 0.0;
  std::cout << "batch " << spec.id << ": " << s.planned << " runs"
            << (options.shard.parts > 1 ? " in shard " + f.shard : std::string()) << ", " << s.skipped
            << " already done, " << s.done << " run now (" << s.failed << " failed) in "
            << fixed(s.wall_seconds, 1) << " s, " << fixed(rate, 1) << " runs/min; results in " << f.out
            << "\n";
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto f = std::make_shared<BatchFlags>();
  CLI::App* cmd = app.add_subcommand("batch", "Run a batch of seeded runs (docs/batch.md)");
  cmd->add_option("batch", f->batch, "Batch file (JSON: base, vary|list, runs, seed, keep)");
  cmd->add_option("--out", f->out, "Results file, one JSON line per run");
  cmd->add_option("--jobs,-j", f->jobs, "Local worker threads (default: every core)")->check(CLI::Range(1, 4096));
  cmd->add_flag("--resume", f->resume, "Skip the runs already in --out (same batch only)");
  cmd->add_option("--shard", f->shard, "Run only part K of M (K/M): runs k with k mod M = K - 1");
  cmd->add_flag("--mpi", f->mpi, "Under mpirun: rank 0 hands out runs and writes, the others run them");
  CLI::App* merge = cmd->add_subcommand("merge", "Join results files of one batch (shards)");
  merge->add_option("inputs", f->merge_inputs, "Results files")->required();
  merge->add_option("--out", f->merge_out, "The merged results, sorted by run index")->required();
  merge->callback([f] {
    const std::size_t n = merge_batch_results(f->merge_inputs, f->merge_out);
    std::cout << "merged " << n << " runs from " << f->merge_inputs.size() << " files into " << f->merge_out
              << "\n";
  });
  cmd->callback([f, merge] {
    if (merge->parsed()) return;
    run_batch_command(*f);
  });
}

}  // namespace dcv::cli
