// The few vector operations the core's floating-point geometry needs (normals, lengths), once:
// every decision that must be exact goes through Predicates.h instead.
#pragma once

#include "Types.h"

#include <cmath>

namespace myomesh
{
inline Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
}
