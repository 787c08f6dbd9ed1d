// Wording shared by the shell-preparation error messages: points are printed with every digit a
// double holds, so the user can find the exact spot in their own data.
#pragma once

#include "Types.h"

#include <string>

namespace myomesh
{
// "(x, y, z)" with 17 significant digits (round-trips every double).
std::string FormatPoint(const Vec3& p);

// A length or ratio in a message: three significant digits ("9.8e-15", "0.831").
std::string FormatNumber(double value);

// "point <inputId> at (x, y, z)".
std::string FormatPointWithId(Id inputId, const Vec3& p);
}
