#pragma once
// Messages from one producer thread fanned out to the browsers that follow them (the live relay's
// monitor messages, the decision tail's lines): each browser has its own queue, a browser that
// reads too slowly loses the droppable messages and never holds up the producer or the others,
// and a browser that connects later first gets the kept messages (the parameters, a backlog).
// `Sub` is the owner's subscriber type, which holds `std::deque<std::string> queue`.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace gliders::view {

template <class Sub>
class Fanout {
 public:
  /// What a published message does to the kept messages a later browser gets first.
  enum class Keep { No, Append, Restart };

  /// `max_queued`: messages waiting per browser before droppable ones are dropped;
  /// `max_kept`: kept messages (the oldest go first).
  Fanout(std::size_t max_queued, std::size_t max_kept) : max_queued_(max_queued), max_kept_(max_kept) {}

  std::shared_ptr<Sub> subscribe() {
    auto s = std::make_shared<Sub>();
    std::lock_guard<std::mutex> lock(mutex_);
    s->queue.assign(kept_.begin(), kept_.end());
    subscribers_.push_back(s);
    return s;
  }

  void publish(std::string msg, bool droppable, Keep keep) {
    std::lock_guard<std::mutex> lock(mutex_);
    publish_locked(std::move(msg), droppable, keep);
    wake_.notify_all();
  }

  /// Several messages under one lock and one wake-up.
  void publish(std::vector<std::string> msgs, bool droppable, Keep keep) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::string& m : msgs) publish_locked(std::move(m), droppable, keep);
    wake_.notify_all();
  }

  /// Every message queued for `s` (waits up to `wait` for the first); empty on timeout or close.
  template <class Rep, class Period>
  std::vector<std::string> next(Sub& s, std::chrono::duration<Rep, Period> wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, wait, [&] { return !s.queue.empty() || closed_; });
    std::vector<std::string> out(std::make_move_iterator(s.queue.begin()), std::make_move_iterator(s.queue.end()));
    s.queue.clear();
    return out;
  }

  /// Wakes every waiting browser; next() no longer waits.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    wake_.notify_all();
  }

  std::uint64_t dropped() const { return dropped_.load(); }

 private:
  void publish_locked(std::string msg, bool droppable, Keep keep) {
    for (auto it = subscribers_.begin(); it != subscribers_.end();) {
      auto s = it->lock();
      if (!s) {
        it = subscribers_.erase(it);
        continue;
      }
      if (droppable && s->queue.size() >= max_queued_) dropped_.fetch_add(1);
      else s->queue.push_back(msg);
      ++it;
    }
    if (keep == Keep::Restart) kept_.clear();
    if (keep != Keep::No) {
      kept_.push_back(std::move(msg));
      if (kept_.size() > max_kept_) kept_.pop_front();
    }
  }

  const std::size_t max_queued_, max_kept_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<std::weak_ptr<Sub>> subscribers_;
  std::deque<std::string> kept_;
  bool closed_ = false;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace gliders::view
