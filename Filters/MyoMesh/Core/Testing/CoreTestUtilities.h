// Minimal checking helpers for the core's unit tests (no framework: a failed check sets the exit code).
#pragma once

#include <cstdlib>
#include <iostream>

namespace myomesh_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}
}

#define MYOMESH_CHECK(condition)                                                                   \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition << std::endl;      \
      ++myomesh_test::Failures();                                                                  \
    }                                                                                              \
  } while (false)

#define MYOMESH_TEST_RESULT() (myomesh_test::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE)
