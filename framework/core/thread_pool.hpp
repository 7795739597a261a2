// A fixed team of threads for the assembly loops: n − 1 workers kept for the pool's lifetime
// plus the calling thread, so a colour-by-colour assembly does not create and join threads per
// colour. run(task) calls task(t) once for every t in [0, size()) — t = 0 on the caller — and
// returns when all are done, rethrowing the first exception (by thread index). Not reentrant:
// one run at a time.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace xefg {

class ThreadPool {
 public:
  explicit ThreadPool(int n_threads);
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  ~ThreadPool();

  [[nodiscard]] int size() const { return static_cast<int>(workers_.size()) + 1; }
  void run(const std::function<void(int)>& task);

 private:
  void work(int t);

  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* task_ = nullptr;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
  std::vector<std::thread> workers_;
};

}  // namespace xefg
