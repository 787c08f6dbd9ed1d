#include "Types.h"

namespace myomesh
{
const char* ToString(TetOrigin origin)
{
  switch (origin)
  {
    case TetOrigin::Front:
      return "front";
    case TetOrigin::AuxiliaryFront:
      return "auxiliary front";
    case TetOrigin::Cavity:
      return "cavity";
    case TetOrigin::Flip:
      return "flip";
    case TetOrigin::Steiner:
      return "Steiner cavity";
    case TetOrigin::Refined:
      return "refined";
    case TetOrigin::Delaunay:
      return "Delaunay cavity";
    case TetOrigin::Improved:
      return "improved (flip)";
    case TetOrigin::Sliver:
      return "sliver point";
    case TetOrigin::Quality:
      return "quality point";
  }
  return "unknown";
}
}
