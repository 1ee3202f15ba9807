#pragma once
// A small thread pool for the fast mode: runs the independent jobs of one phase (one job = all
// datagrams of one client) on a few threads and returns when every job is done. The caller's
// thread works too, so `threads` = 1 means no extra thread at all. Which thread runs which job
// does not matter to the result: a job touches only its own client, and the caller applies
// the results afterwards in a fixed order.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gliders::server {

class PhasePool {
 public:
  /// `threads` counts the calling thread; values below 1 count as 1.
  explicit PhasePool(int threads);
  ~PhasePool();
  PhasePool(const PhasePool&) = delete;
  PhasePool& operator=(const PhasePool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Calls job(k) once for every k in [0, n), spread over the threads; returns when all calls
  /// have returned. The first exception a job threw is rethrown here, after the others ended.
  void run(std::size_t n, const std::function<void(std::size_t)>& job);

 private:
  void worker_loop();
  /// Claims and runs jobs of the current phase until none is left.
  void drain(std::unique_lock<std::mutex>& lock);

  std::mutex mutex_;
  std::condition_variable work_ready_;  // workers: a phase has unclaimed jobs, or stop
  std::condition_variable phase_done_;  // caller: every job of the phase has returned
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t n_ = 0, next_ = 0, completed_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::jthread> workers_;
};

}  // namespace gliders::server
