// Independent jobs run side by side on the machine's cores (std::thread, no pool kept): the callers take the
// results in their own order afterwards, so what they compute is the same as on one core.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace polycube
{

// Calls job(i) for every i in [0, count), on up to hardware_concurrency threads (the calling one included);
// each i once. The first exception a job throws is rethrown here once every thread has stopped.
template <class Job>
void ParallelFor(size_t count, const Job& job)
{
  const size_t threads = std::min<size_t>(count, std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<size_t> next{ 0 };
  std::exception_ptr failure;
  std::mutex failureLock;
  auto work = [&]() {
    for (size_t i = next++; i < count; i = next++)
      try
      {
        job(i);
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(failureLock);
        if (!failure)
          failure = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
}

} // namespace polycube
