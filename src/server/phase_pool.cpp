// PhasePool (see phase_pool.h): a mutex-guarded job counter; the lock is held only to claim a
// job index or to count a finished one, never while a job runs.
#include "phase_pool.h"

#include <algorithm>
#include <utility>

namespace gliders::server {

PhasePool::PhasePool(int threads) {
  const int extra = std::max(1, threads) - 1;
  workers_.reserve(static_cast<std::size_t>(extra));
  for (int i = 0; i < extra; ++i) workers_.emplace_back([this] { worker_loop(); });
}

PhasePool::~PhasePool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  workers_.clear();  // joins
}

void PhasePool::drain(std::unique_lock<std::mutex>& lock) {
  while (next_ < n_) {
    const std::size_t k = next_++;
    const auto* job = job_;
    lock.unlock();
    std::exception_ptr err;
    try {
      (*job)(k);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    if (err && !error_) error_ = err;
    if (++completed_ == n_) phase_done_.notify_one();
  }
}

void PhasePool::worker_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_ready_.wait(lock, [this] { return stopping_ || next_ < n_; });
    if (stopping_) return;
    drain(lock);
  }
}

void PhasePool::run(std::size_t n, const std::function<void(std::size_t)>& job) {
  if (n == 0) return;
  std::unique_lock lock(mutex_);
  job_ = &job;
  n_ = n;
  next_ = 0;
  completed_ = 0;
  error_ = nullptr;
  // Wake only as many workers as there are jobs beyond the caller's first one.
  if (n > 1) {
    if (n - 1 >= workers_.size()) work_ready_.notify_all();
    else
      for (std::size_t i = 0; i + 1 < n; ++i) work_ready_.notify_one();
  }
  drain(lock);
  phase_done_.wait(lock, [this] { return completed_ == n_; });
  // A worker that wakes late finds next_ == n_ and goes back to sleep.
  job_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace gliders::server
