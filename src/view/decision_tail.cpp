// The decision streams of running players, followed and fanned out (decision_tail.h).
#include "gliders/view/decision_tail.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <thread>

#include "fanout.h"

namespace gliders::view {

namespace fs = std::filesystem;

JsonlFollower::JsonlFollower(fs::path dir, std::uintmax_t first_read_max)
    : dir_(std::move(dir)), first_read_max_(first_read_max) {}

std::vector<std::string> JsonlFollower::poll() {
  std::vector<std::string> lines;
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".jsonl" && it->is_regular_file(ec)) found.push_back(it->path());
  std::sort(found.begin(), found.end());
  for (const fs::path& p : found) {
    const std::string name = p.filename().string();
    auto it = std::find_if(files_.begin(), files_.end(), [&](const auto& f) { return f.first == name; });
    const bool first_time = it == files_.end();
    if (first_time) it = files_.insert(files_.end(), {name, File{}});
    File& f = it->second;
    const std::uintmax_t size = fs::file_size(p, ec);
    if (ec) continue;
    if (size < f.offset) f = File{};  // truncated: the player started again
    if (first_time && size > first_read_max_) {
      f.offset = size - first_read_max_;
      f.partial = "\x01";  // skip up to the first line end: a line cut in the middle
    }
    if (size == f.offset) continue;
    std::ifstream in(p, std::ios::binary);
    if (!in) continue;
    in.seekg(static_cast<std::streamoff>(f.offset));
    std::string chunk(static_cast<std::size_t>(size - f.offset), '\0');
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    chunk.resize(static_cast<std::size_t>(in.gcount()));
    f.offset += chunk.size();
    std::size_t from = 0;
    for (;;) {
      const std::size_t nl = chunk.find('\n', from);
      if (nl == std::string::npos) break;
      std::string line = f.partial + chunk.substr(from, nl - from);
      const bool cut = !f.partial.empty() && f.partial[0] == '\x01';
      f.partial.clear();
      from = nl + 1;
      if (cut) continue;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) lines.push_back(std::move(line));
    }
    f.partial += chunk.substr(from);
  }
  return lines;
}

struct DecisionTail::Subscriber {
  std::deque<std::string> queue;
};

struct DecisionTail::Impl {
  DecisionTailOptions opt;
  std::thread thread;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> lines{0};
  std::mutex mutex;  // the polling thread's sleep
  std::condition_variable wake;
  Fanout<Subscriber> fan;

  explicit Impl(DecisionTailOptions o) : opt(std::move(o)), fan(opt.max_queued, opt.backlog) {}

  void run() {
    JsonlFollower follower(opt.dir, opt.first_read_max);
    while (!stopping.load()) {
      auto got = follower.poll();
      lines.fetch_add(got.size());
      if (!got.empty()) fan.publish(std::move(got), true, Fanout<Subscriber>::Keep::Append);
      std::unique_lock<std::mutex> lock(mutex);
      wake.wait_for(lock, opt.poll, [&] { return stopping.load(); });
    }
  }
};

DecisionTail::DecisionTail(DecisionTailOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
DecisionTail::~DecisionTail() { stop(); }

Result<void> DecisionTail::start() {
  Impl& I = *impl_;
  std::error_code ec;
  if (fs::exists(I.opt.dir, ec) && !fs::is_directory(I.opt.dir, ec))
    return fail("--live-debug", 0, I.opt.dir.string() + ": not a directory");
  I.thread = std::thread([&I] { I.run(); });
  return {};
}

void DecisionTail::stop() {
  Impl& I = *impl_;
  if (I.stopping.exchange(true)) return;
  {
    std::lock_guard<std::mutex> lock(I.mutex);
    I.wake.notify_all();
  }
  I.fan.close();
  if (I.thread.joinable()) I.thread.join();
}

bool DecisionTail::stopped() const { return impl_->stopping.load(); }

std::shared_ptr<DecisionTail::Subscriber> DecisionTail::subscribe() { return impl_->fan.subscribe(); }

std::vector<std::string> DecisionTail::next(Subscriber& s, std::chrono::milliseconds wait) {
  return impl_->fan.next(s, wait);
}

DecisionTail::Counts DecisionTail::counts() const { return {impl_->lines.load(), impl_->fan.dropped()}; }

}  // namespace gliders::view
