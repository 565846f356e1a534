// The study over MPI ranks (study_mpi_distributed.hpp, protocol in statistics/study_mpi.hpp).
//
// Every rank: prepare_study, one collective check that every rank prepared (MPI_Allreduce of
// the first failing rank, whose status and message are then broadcast), its items
// (item % ranks == rank) on a runner thread, while the calling thread (the only one that calls
// MPI: MPI_THREAD_FUNNELED) exchanges progress. Ranks other than 0 send {done, last item,
// finished} to rank 0 at most every 0.25 s and once when finished, then their outputs as one
// byte payload (study_transport.hpp); rank 0 drains the progress messages until every rank
// has finished, then receives the payloads in rank order and puts each output into its item's
// slot. Waits poll with a short sleep instead of blocking in MPI, so a waiting rank does not
// spin a core that another rank (or its threads) could use.
#include "statistics/study_mpi_distributed.hpp"

#include <stdexcept>

#ifdef BLADEROW_HAVE_MPI
// The C API only (OpenMPI / MPICH would otherwise pull in the deprecated C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "facade/checks.hpp"
#include "statistics/study_runner.hpp"
#include "statistics/study_transport.hpp"
#endif

namespace bladerow::detail {

#ifndef BLADEROW_HAVE_MPI

StudyResult distributed_study(int, int, const StudySpec&, const StudyOptions&) {
  throw std::logic_error("run_study_mpi: bladerow was built without MPI (BLADEROW_WITH_MPI)");
}

#else

namespace {

constexpr int kTagProgress = 1401;
constexpr int kTagSize = 1402;
constexpr int kTagData = 1403;
constexpr std::size_t kChunk = std::size_t{1} << 30;  // MPI counts are int
constexpr auto kPoll = std::chrono::milliseconds(5);
constexpr auto kReportEvery = std::chrono::milliseconds(250);

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The ranks on this node (MPI-3 shared-memory split): the default thread count's divisor.
int ranks_on_node() {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int n = 1;
  MPI_Comm_size(node, &n);
  MPI_Comm_free(&node);
  return n;
}

/// True when every rank prepared; otherwise every rank's result gets the status and message
/// of the lowest failing rank (collective).
bool every_rank_prepared(int rank, int ranks, StudyResult& result) {
  const int mine = result.IsSolutionUsable() ? ranks : rank;
  int first = ranks;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == ranks) return true;
  int status = static_cast<int>(result.status);
  MPI_Bcast(&status, 1, MPI_INT, first, MPI_COMM_WORLD);
  std::string message = result.message;
  std::uint64_t length = message.size();
  MPI_Bcast(&length, 1, MPI_UINT64_T, first, MPI_COMM_WORLD);
  message.resize(length);
  MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, first, MPI_COMM_WORLD);
  result.status = static_cast<Status>(status);
  result.message = rank == first ? message : "MPI rank " + std::to_string(first) + ": " + message;
  return false;
}

void wait_polling(MPI_Request& request) {
  for (int flag = 0;;) {
    MPI_Test(&request, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    std::this_thread::sleep_for(kPoll);
  }
}

void send_bytes(const std::vector<char>& bytes) {
  std::uint64_t n = bytes.size();
  MPI_Request r;
  MPI_Isend(&n, 1, MPI_UINT64_T, 0, kTagSize, MPI_COMM_WORLD, &r);
  wait_polling(r);
  for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
    const int count = static_cast<int>(std::min(kChunk, bytes.size() - at));
    MPI_Isend(bytes.data() + at, count, MPI_BYTE, 0, kTagData, MPI_COMM_WORLD, &r);
    wait_polling(r);
  }
}

std::vector<char> receive_bytes(int from) {
  std::uint64_t n = 0;
  MPI_Recv(&n, 1, MPI_UINT64_T, from, kTagSize, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::vector<char> bytes(n);
  for (std::size_t at = 0; at < n; at += kChunk) {
    const int count = static_cast<int>(std::min<std::size_t>(kChunk, n - at));
    MPI_Recv(bytes.data() + at, count, MPI_BYTE, from, kTagData, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  return bytes;
}

/// This rank's items, run on a thread of their own (run_items' pool inside it).
struct LocalRun {
  std::vector<std::size_t> items;
  RankPayload payload;
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> last_item{0};
  std::atomic<bool> finished{false};
};

/// Rank 0's view of the progress of every rank, and the serialised user callback.
struct Progress {
  const StudySpec* spec = nullptr;
  const StudyOptions* options = nullptr;
  std::size_t total = 0;
  Clock::time_point start;
  std::atomic<std::size_t> remote{0};  ///< samples the other ranks reported
  std::mutex mutex;

  void report(std::size_t done, std::size_t item) {
    if (!options->on_sample) return;
    const std::lock_guard<std::mutex> lock(mutex);
    SampleProgress p;
    p.done = done;
    p.total = total;
    p.level_index = item_level(*spec, item);
    p.sample = item_sample(*spec, item);
    p.seconds = since(start);
    options->on_sample(p);
  }
};

void run_local(const PreparedStudy& st, int threads, LocalRun& local, Progress* progress) {
  const auto on_done = [&](std::size_t j) {
    const std::size_t done = ++local.done;
    local.last_item = local.items[j];
    if (progress) progress->report(done + progress->remote, local.items[j]);
  };
  StudyResult s;
  detail::guarded(s, [&] {
    run_items(st, local.items, threads, local.payload.outputs, on_done);
    s.status = Status::Converged;
  });
  local.payload.status = s.status;
  local.payload.message = s.message;
  local.finished = true;
}

/// Rank != 0: progress reports until the local run finished, then the payload.
void serve_root(LocalRun& local) {
  std::size_t sent = 0;
  auto last = Clock::now();
  const auto send = [&](std::uint64_t finished) {
    std::uint64_t msg[3] = {local.done, local.last_item, finished};
    MPI_Request r;
    MPI_Isend(msg, 3, MPI_UINT64_T, 0, kTagProgress, MPI_COMM_WORLD, &r);
    wait_polling(r);
    sent = msg[0];
    last = Clock::now();
  };
  while (!local.finished) {
    std::this_thread::sleep_for(kPoll);
    if (local.done != sent && Clock::now() - last >= kReportEvery) send(0);
  }
  send(1);
  send_bytes(pack_payload(local.payload));
}

/// Rank 0: drains the other ranks' progress until every rank (this one too) has finished.
void collect_progress(int ranks, const LocalRun& local, Progress& progress) {
  std::vector<std::uint64_t> reported(static_cast<std::size_t>(ranks), 0);
  int finished = 0;
  while (!local.finished || finished < ranks - 1) {
    for (int flag = 1; flag;) {
      MPI_Status s;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagProgress, MPI_COMM_WORLD, &flag, &s);
      if (!flag) break;
      std::uint64_t msg[3];
      MPI_Recv(msg, 3, MPI_UINT64_T, s.MPI_SOURCE, kTagProgress, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::uint64_t& seen = reported[static_cast<std::size_t>(s.MPI_SOURCE)];
      const bool changed = msg[0] != seen;
      progress.remote += msg[0] - seen;
      seen = msg[0];
      finished += msg[2] != 0 ? 1 : 0;
      if (changed) progress.report(local.done + progress.remote, msg[1]);
    }
    std::this_thread::sleep_for(kPoll);
  }
}

/// Rank 0: every rank's outputs into item order (result's status on a failure).
std::vector<ItemOutput> gather_outputs(int ranks, std::size_t total, LocalRun& local,
                                       StudyResult& result) {
  std::vector<ItemOutput> all(total);
  const auto fail = [&](int r, Status status, const std::string& message) {
    if (!result.IsSolutionUsable()) return;
    result.status = status;
    result.message = "MPI rank " + std::to_string(r) + ": " + message;
  };
  for (int r = 0; r < ranks; ++r) {
    RankPayload p = r == 0 ? std::move(local.payload) : unpack_payload(receive_bytes(r));
    const std::size_t expected =
        (total + static_cast<std::size_t>(ranks - r - 1)) / static_cast<std::size_t>(ranks);
    if (p.status != Status::Converged) fail(r, p.status, p.message);
    if (p.outputs.size() != expected) {
      fail(r, Status::Failed,
           "sent " + std::to_string(p.outputs.size()) + " samples, expected " +
               std::to_string(expected));
      continue;
    }
    for (std::size_t j = 0; j < expected; ++j) {
      all[static_cast<std::size_t>(r) + j * static_cast<std::size_t>(ranks)] =
          std::move(p.outputs[j]);
    }
  }
  return all;
}

}  // namespace

StudyResult distributed_study(int rank, int ranks, const StudySpec& spec,
                              const StudyOptions& options) {
  StudyResult result;
  result.ranks = ranks;
  result.root = rank == 0;
  std::optional<PreparedStudy> st;
  const std::size_t total =
      spec.levels.size() * static_cast<std::size_t>(std::max(spec.samples, 0));
  const std::size_t mine = total / static_cast<std::size_t>(ranks) +
                           (static_cast<std::size_t>(rank) < total % ranks ? 1 : 0);
  const int node_ranks = ranks_on_node();
  int threads = 1;
  detail::guarded(result, [&] {
    threads = study_threads(options.threads, mine, node_ranks);
    st.emplace(prepare_study(spec));
    result.status = Status::Converged;
  });
  if (!every_rank_prepared(rank, ranks, result)) return result;
  result.threads = threads;
  const auto start = Clock::now();
  LocalRun local;
  for (std::size_t item = static_cast<std::size_t>(rank); item < total;
       item += static_cast<std::size_t>(ranks)) {
    local.items.push_back(item);
  }
  Progress progress;
  progress.spec = &spec;
  progress.options = &options;
  progress.total = total;
  progress.start = start;
  std::thread runner(run_local, std::cref(*st), threads, std::ref(local),
                     rank == 0 ? &progress : nullptr);
  if (rank != 0) {
    serve_root(local);
    runner.join();
    result.status = local.payload.status;
    result.message = local.payload.status == Status::Converged
                         ? "MPI rank " + std::to_string(rank) + " of " + std::to_string(ranks) +
                               ": " + std::to_string(local.items.size()) +
                               " samples, gathered on rank 0"
                         : local.payload.message;
    result.seconds = since(start);
    return result;
  }
  collect_progress(ranks, local, progress);
  runner.join();
  std::vector<ItemOutput> all = gather_outputs(ranks, total, local, result);
  if (result.IsSolutionUsable()) finish_study(*st, all, threads, ranks, result);
  result.seconds = since(start);
  return result;
}

#endif

}  // namespace bladerow::detail
