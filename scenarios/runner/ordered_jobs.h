// Independent jobs on worker threads, their results handed out in job order whatever order they
// finish in: what makes the scenario runner and the benchmark give the same results for any
// number of workers (each job must depend only on its index).
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace susano::scenarios {

/// Runs `work(i)` for i in [0, count) on `workers` threads (at least one). `on_result(i, result)`
/// (may be empty) is called from the calling thread in order of i, as soon as a result and all
/// before it are in. The first exception a job throws (in job order) stops the handing out of
/// new jobs and is rethrown once the workers have stopped. Returns the results in job order.
template <typename Result>
std::vector<Result> run_in_order(
    std::size_t count, int workers, const std::function<Result(std::size_t)>& work,
    const std::function<void(std::size_t, const Result&)>& on_result = {}) {
  std::vector<std::optional<Result>> results(count);
  std::vector<std::exception_ptr> errors(count);
  std::vector<char> done(count, 0);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};

  const auto worker = [&] {
    while (true) {
      const std::size_t job = next.fetch_add(1);
      if (job >= count) return;
      std::optional<Result> r;
      std::exception_ptr error;
      try {
        r.emplace(work(job));
      } catch (...) {
        error = std::current_exception();
      }
      {
        const std::lock_guard<std::mutex> lock(mutex);
        results[job] = std::move(r);
        errors[job] = error;
        done[job] = 1;
      }
      ready.notify_all();
    }
  };

  const std::size_t threads_wanted =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, workers)), count);
  std::vector<std::thread> threads;
  threads.reserve(threads_wanted);
  for (std::size_t i = 0; i < threads_wanted; ++i) threads.emplace_back(worker);

  std::exception_ptr failure;
  for (std::size_t job = 0; job < count && !failure; ++job) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return done[job] != 0; });
    lock.unlock();
    if (errors[job]) {
      failure = errors[job];
      next.store(count);  // no new jobs; the running ones finish
      break;
    }
    if (on_result) {
      try {
        on_result(job, *results[job]);
      } catch (...) {
        failure = std::current_exception();
        next.store(count);
      }
    }
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);

  std::vector<Result> out;
  out.reserve(count);
  for (std::optional<Result>& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace susano::scenarios
