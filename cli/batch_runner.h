#pragma once
/// \file
/// Executing a batch (docs/batch.md): the runs not yet in the results file, on local threads
/// or on MPI ranks, each result appended as one line and flushed to disk as soon as the run
/// ends, so that a killed batch loses at most the runs in flight.

#include <cstddef>
#include <string>

#include "batch_file.h"
#include "dcv/analysis/batch_plan.h"
#include "dcv/analysis/batch_run.h"

namespace dcv::cli {

struct BatchOptions {
  std::string batch_path;    ///< for messages
  std::string out;           ///< the results file (JSON lines)
  std::size_t jobs = 1;      ///< local worker threads
  bool resume = false;       ///< skip the runs already in `out` (same batch id required)
  Shard shard{};             ///< run only this part of the batch
  bool mpi = false;          ///< ranks take runs dynamically (rank 0 coordinates and writes)
};

struct BatchSummary {
  std::size_t planned = 0;   ///< runs of this shard
  std::size_t skipped = 0;   ///< already in the results file (--resume)
  std::size_t done = 0;      ///< run now
  std::size_t failed = 0;    ///< of those, status "failed"
  double wall_seconds = 0.0;
  bool coordinator = true;   ///< false on MPI ranks other than 0 (they print nothing)
};

/// One run of the batch: run k's config and seed, its outcome as a results line; the trace is
/// written next to the results when spec.keep is kTrace. Never throws for a failing run: the
/// exception's message is recorded with status "failed".
BatchRunResult run_batch_member(const BatchSpec& spec, std::size_t k, const std::string& out);

/// Runs the batch. \throws InputError for an unwritable results file, a results file of
/// another batch, or one that exists without --resume.
BatchSummary run_batch(const BatchSpec& spec, const BatchOptions& options);

/// `batch merge`: the lines of `inputs` sorted by index into `out` (atomically). \throws
/// InputError for lines of different batches or a run index present twice.
std::size_t merge_batch_results(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace dcv::cli
