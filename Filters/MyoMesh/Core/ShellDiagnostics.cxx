#include "ShellDiagnostics.h"

#include <limits>
#include <sstream>

namespace myomesh
{
std::string FormatPoint(const Vec3& p)
{
  std::ostringstream text;
  text.precision(std::numeric_limits<double>::max_digits10);
  text << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return text.str();
}

std::string FormatNumber(double value)
{
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

std::string FormatPointWithId(Id inputId, const Vec3& p)
{
  return "point " + std::to_string(inputId) + " at " + FormatPoint(p);
}
}
