// Minimal checking helpers for the core's unit tests (no framework: a failed check sets the exit code).
#pragma once

#include "Quality.h"
#include "Types.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace myomesh_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline double WorstRadiusRatio(const std::vector<myomesh::Vec3>& p, const std::vector<myomesh::Tet>& tets)
{
  double worst = 1.0;
  for (const myomesh::Tet& t : tets)
  {
    worst = std::min(worst, myomesh::RadiusRatio(p[t[0]], p[t[1]], p[t[2]], p[t[3]]));
  }
  return worst;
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
