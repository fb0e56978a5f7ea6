// The MPI schedule (schedule.h). Compiled only when CMake finds MPI.
#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "schedule.h"

namespace vls_sweep {

using nlohmann::json;

namespace {

enum Tag : int { kRequest = 1, kResult = 2, kTask = 3, kStop = 4 };

void send_text(const std::string& text, int dest, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& probed) {
  int size = 0;
  MPI_Get_count(&probed, MPI_CHAR, &size);
  std::string text(static_cast<std::size_t>(size), '\0');
  MPI_Recv(text.data(), size, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

json task_json(int p, const ParentSolution& s) {
  return {{"point", p}, {"parent", s.index}, {"status", s.status}, {"guess", s.guess_json}, {"relaxed", s.relaxed}};
}

ParentSolution parent_from(const json& t) {
  ParentSolution s;
  s.index = t.at("parent").get<int>();
  s.status = t.at("status").get<std::string>();
  s.guess_json = t.at("guess").get<std::string>();
  s.relaxed = t.at("relaxed").get<bool>();
  return s;
}

json outcome_json(const PointOutcome& o) {
  return {{"record", o.record.to_json()}, {"solution", o.guess_json}, {"relaxed", o.relaxed}};
}

PointOutcome outcome_from(const json& j) {
  PointOutcome o;
  o.record = PointRecord::from_json(j.at("record"));
  o.guess_json = j.at("solution").get<std::string>();
  o.relaxed = j.at("relaxed").get<bool>();
  return o;
}

// Waits for a message from `source` without spinning: OpenMPI's blocking
// probe busy-polls, which on a shared machine takes a core from the solves.
MPI_Status wait_for(int source) {
  MPI_Status st;
  int flag = 0;
  while (MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), !flag)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return st;
}

// Ranks ≥ 1: ask, solve, answer, until told to stop.
void worker(const SweepSettings& settings, int rank) {
  send_text("", 0, kRequest);
  for (;;) {
    const MPI_Status st = wait_for(0);
    const std::string text = receive_text(st);
    if (st.MPI_TAG == kStop) return;
    const json t = json::parse(text);
    const PointOutcome o = solve_point(settings, t.at("point").get<int>(), parent_from(t), rank);
    send_text(outcome_json(o).dump(), 0, kResult);
  }
}

// Rank 0's own solver thread: one task at a time, handed over by the
// dispatcher (which alone calls MPI).
class LocalWorker {
 public:
  explicit LocalWorker(const SweepSettings& settings) : settings_(settings), thread_([this] { loop(); }) {}
  ~LocalWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void give(int p, ParentSolution parent) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = std::make_pair(p, std::move(parent));
    }
    cv_.notify_all();
  }
  std::optional<PointOutcome> take_result() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<PointOutcome> r = std::move(result_);
    result_.reset();
    return r;
  }

 private:
  void loop() {
    for (;;) {
      std::pair<int, ParentSolution> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        cv_.wait(lock, [this] { return stop_ || task_.has_value(); });
        if (stop_) return;
        task = std::move(*task_);
        task_.reset();
        busy_ = true;
      }
      PointOutcome o = solve_point(settings_, task.first, task.second, 0);
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(o);
      busy_ = false;
    }
  }
  const SweepSettings& settings_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::pair<int, ParentSolution>> task_;
  std::optional<PointOutcome> result_;
  bool busy_ = false, stop_ = false;
  std::thread thread_;
};

// Ready points: the spine (first altitude) first, then by number.
struct ReadyOrder {
  const Grid* grid;
  bool operator()(int a, int b) const {
    const bool sa = grid->altitude_index(a) == 0, sb = grid->altitude_index(b) == 0;
    if (sa != sb) return sa;
    return a < b;
  }
};

RunStats dispatcher(const SweepSettings& settings, Ledger& ledger, const RunOptions& options, int size) {
  const auto t0 = std::chrono::steady_clock::now();
  const Grid& grid = settings.grid;
  const int total = grid.size();
  RunStats stats;
  stats.ranks = size;
  std::set<int, ReadyOrder> ready(ReadyOrder{&grid});
  for (int p = 0; p < total; ++p) {
    const int parent = grid.parent(p);
    if (!ledger.done(p) && (parent < 0 || ledger.done(parent))) ready.insert(p);
  }
  std::vector<int> idle_ranks;
  std::vector<bool> asked(size, false);
  int in_flight = 0, dispatched = 0;
  LocalWorker local(settings);
  bool local_busy = false;
  auto finish = [&](const PointOutcome& o) {
    ledger.add(o);
    ++stats.solved_here;
    --in_flight;
    for (int c : grid.children(o.record.index))
      if (!ledger.done(c)) ready.insert(c);
    if (options.say) options.say(progress_line(o.record, ledger.num_done(), total));
  };
  auto may_dispatch = [&] { return options.max_points < 0 || dispatched < options.max_points; };
  while (ledger.num_done() < total) {
    bool progressed = false;
    int flag = 0;
    MPI_Status st;
    while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), flag) {
      const std::string text = receive_text(st);
      if (st.MPI_TAG == kResult) finish(outcome_from(json::parse(text)));
      asked[st.MPI_SOURCE] = true;
      idle_ranks.push_back(st.MPI_SOURCE);
      progressed = true;
    }
    if (local_busy) {
      if (std::optional<PointOutcome> o = local.take_result()) {
        finish(*o);
        local_busy = false;
        progressed = true;
      }
    }
    while (!ready.empty() && may_dispatch() && (!local_busy || !idle_ranks.empty())) {
      const int p = *ready.begin();
      ready.erase(ready.begin());
      const ParentSolution parent = ledger.parent_solution(p);
      if (!local_busy) {
        local.give(p, parent);
        local_busy = true;
      } else {
        const int rank = idle_ranks.back();
        idle_ranks.pop_back();
        send_text(task_json(p, parent).dump(), rank, kTask);
      }
      ++in_flight;
      ++dispatched;
      progressed = true;
    }
    if (in_flight == 0 && (ready.empty() || !may_dispatch())) break;  // done, or stopped by max_points
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // Every worker waits for a task now (its first request may still be in
  // flight): collect the outstanding requests, then stop everyone.
  for (int r = 1; r < size; ++r) {
    if (!asked[r]) receive_text(wait_for(r));
    send_text("", r, kStop);
  }
  stats.complete = ledger.num_done() == total;
  stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace

RunStats run_mpi(const SweepSettings& settings, Ledger* ledger, const RunOptions& options) {
  int rank = 0, size = 1;
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank);  // not MPI_Comm_rank: see main.cc (MUMPS's stubs)
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) return run_serial(settings, *ledger, options);
  if (rank == 0) return dispatcher(settings, *ledger, options, size);
  worker(settings, rank);
  RunStats stats;
  stats.ranks = size;
  return stats;
}

}  // namespace vls_sweep
