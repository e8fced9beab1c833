// Common/ParallelFor.h: every job once, whatever the number of cores, and a job's exception reaches the caller
// after every thread has stopped.
#include "Common/ParallelFor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

using namespace polycube;

TEST(ParallelFor, EveryJobRunsOnce)
{
  for (size_t count : { 0, 1, 2, 7, 100 })
  {
    std::vector<std::atomic<int>> runs(count);
    ParallelFor(count, [&](size_t i) { ++runs[i]; });
    for (size_t i = 0; i < count; ++i)
      EXPECT_EQ(runs[i].load(), 1) << count << " jobs, job " << i;
  }
}

TEST(ParallelFor, AJobsExceptionIsRethrownOnceAllHaveStopped)
{
  std::atomic<int> finished{ 0 };
  EXPECT_THROW(ParallelFor(50,
                 [&](size_t i) {
                   if (i == 3)
                     throw std::runtime_error("job 3");
                   ++finished;
                 }),
    std::runtime_error);
  EXPECT_EQ(finished.load(), 49); // the others still ran
}
