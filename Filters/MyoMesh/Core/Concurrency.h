// Two independent pieces of work on the machine's second core, when it has one.
#pragma once

#include <exception>
#include <future>
#include <thread>

namespace myomesh
{
// Runs `first` on another thread and `second` on this one, and returns when both are done; with
// one core, or when no thread can be started, both run here, `first` first. Neither may touch
// what the other reads or writes: the results then do not depend on which ran where. An
// exception of `first` is rethrown before one of `second`.
template <typename First, typename Second>
void RunBoth(First&& first, Second&& second)
{
  std::future<void> other;
  if (std::thread::hardware_concurrency() > 1)
  {
    try
    {
      // By reference: should the thread not start, `first` is still there to run here.
      other = std::async(std::launch::async, [&first] { first(); });
    }
    catch (const std::exception&) // no thread (std::system_error), or no memory for its state
    {
      other = std::future<void>();
    }
  }
  if (!other.valid())
  {
    first();
    second();
    return;
  }
  std::exception_ptr secondFailed;
  try
  {
    second();
  }
  catch (...)
  {
    secondFailed = std::current_exception();
  }
  other.get(); // waits; rethrows the first's exception
  if (secondFailed)
  {
    std::rethrow_exception(secondFailed);
  }
}
}
