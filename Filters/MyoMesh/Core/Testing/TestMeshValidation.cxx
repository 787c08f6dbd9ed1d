// The independent mesh checker on a unit cube cut into five tetrahedra, and on each way a mesh can
// be broken: every defect must be caught, by the counter meant for it.
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Predicates.h"

#include <cmath>
#include <iostream>

using namespace myomesh;

namespace
{
// Cube corner i has coordinates (bit 0, bit 1, bit 2) of i, scaled and shifted.
std::vector<Vec3> CubePoints(double scale, const Vec3& offset)
{
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i)
  {
    points.push_back({ offset[0] + scale * (i & 1), offset[1] + scale * ((i >> 1) & 1),
      offset[2] + scale * ((i >> 2) & 1) });
  }
  return points;
}

// The five-tetrahedron cube: the central tetrahedron on the even corners 0,3,5,6 and one corner
// tetrahedron at each odd corner. Written in VTK_TETRA order (checked below with Orient3D, so a
// typo here shows up as a failure, not as a silently different test).
std::vector<Tet> CubeTets()
{
  return { { 0, 3, 6, 5 }, { 1, 0, 5, 3 }, { 2, 0, 3, 6 }, { 4, 0, 6, 5 }, { 7, 3, 5, 6 } };
}

// The cube's twelve boundary triangles, outwards: each square is cut along its diagonal between
// even corners, as the five tetrahedra cut it.
std::vector<Tri> CubeBoundary()
{
  return {
    { 0, 3, 1 }, { 0, 2, 3 }, // z = 0
    { 4, 5, 6 }, { 7, 6, 5 }, // z = 1
    { 0, 1, 5 }, { 0, 5, 4 }, // y = 0
    { 2, 6, 3 }, { 7, 3, 6 }, // y = 1
    { 0, 4, 6 }, { 0, 6, 2 }, // x = 0
    { 1, 3, 5 }, { 7, 5, 3 }, // x = 1
  };
}

bool OnlyVolumeWrong(const ValidationReport& r)
{
  return r.nonPositiveTets == 0 && r.overusedFaces == 0 && r.missingBoundaryFaces == 0 &&
    r.extraBoundaryFaces == 0 && r.misorientedBoundaryFaces == 0;
}

void Print(const char* name, const ValidationReport& r)
{
  std::cout << name << ": valid " << r.valid << " tets " << r.tets << " nonPositive "
            << r.nonPositiveTets << " overused " << r.overusedFaces << " missing "
            << r.missingBoundaryFaces << " extra " << r.extraBoundaryFaces << " misoriented "
            << r.misorientedBoundaryFaces << " volume " << r.meshVolume << " / " << r.shellVolume
            << " error " << r.relativeVolumeError << "\n"
            << r.message;
}
}

int main()
{
  const std::vector<Vec3> points = CubePoints(1.0, { 0, 0, 0 });
  const std::vector<Tet> tets = CubeTets();
  const std::vector<Tri> boundary = CubeBoundary();

  // The set-up itself: positive tetrahedra, outward faces (their normal points away from the
  // centre).
  for (const Tet& t : tets)
  {
    MYOMESH_CHECK(exact::Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) > 0);
  }
  const Vec3 centre{ 0.5, 0.5, 0.5 };
  for (const Tri& f : boundary)
  {
    MYOMESH_CHECK(exact::Orient3D(points[f[0]], points[f[1]], points[f[2]], centre) < 0);
  }

  // Valid, at unit scale, far from the origin and tiny.
  {
    const ValidationReport r = ValidateMesh(points, tets, boundary);
    Print("cube", r);
    MYOMESH_CHECK(r.valid);
    MYOMESH_CHECK(r.tets == 5);
    MYOMESH_CHECK(OnlyVolumeWrong(r));
    MYOMESH_CHECK(std::abs(r.meshVolume - 1.0) < 1e-14);
    MYOMESH_CHECK(std::abs(r.shellVolume - 1.0) < 1e-14);
    MYOMESH_CHECK(r.relativeVolumeError < 1e-14);
    MYOMESH_CHECK(r.message.empty());
  }
  for (const auto& [scale, offset] : { std::pair<double, Vec3>{ 1.0, { 1e5, -1e5, 1e5 } },
         std::pair<double, Vec3>{ 1e-5, { 0, 0, 0 } },
         std::pair<double, Vec3>{ 1e-5, { 1.0, 2.0, 3.0 } } })
  {
    const ValidationReport r = ValidateMesh(CubePoints(scale, offset), tets, boundary);
    Print("moved cube", r);
    MYOMESH_CHECK(r.valid);
    MYOMESH_CHECK(r.relativeVolumeError < 1e-9);
  }

  // One tetrahedron inverted: its faces are the same sets with the same opposite vertices, so only
  // the orientation (and the volume) can tell.
  {
    std::vector<Tet> bad = tets;
    std::swap(bad[2][0], bad[2][1]);
    const ValidationReport r = ValidateMesh(points, bad, boundary);
    Print("flipped", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.nonPositiveTets == 1);
    MYOMESH_CHECK(r.overusedFaces == 0 && r.missingBoundaryFaces == 0 && r.extraBoundaryFaces == 0);
    MYOMESH_CHECK(r.message.find("tet 2") != std::string::npos);
  }

  // A flat tetrahedron (a vertex moved into the opposite face's plane).
  {
    std::vector<Vec3> flat = points;
    flat[7] = { 0.5, 0.75, 0.75 }; // exactly on the plane of 3, 5, 6: x + y + z = 2
    const ValidationReport r = ValidateMesh(flat, tets, boundary);
    Print("flat", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.nonPositiveTets == 1);
    MYOMESH_CHECK(r.message.find("flat") != std::string::npos);
  }

  // One corner tetrahedron removed: its three cube faces are gone and the central tetrahedron's
  // face 3,5,6 is exposed.
  {
    std::vector<Tet> bad = tets;
    bad.pop_back();
    const ValidationReport r = ValidateMesh(points, bad, boundary);
    Print("removed", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.nonPositiveTets == 0);
    MYOMESH_CHECK(r.missingBoundaryFaces == 3);
    MYOMESH_CHECK(r.extraBoundaryFaces == 1);
    MYOMESH_CHECK(r.overusedFaces == 0);
    MYOMESH_CHECK(std::abs(r.relativeVolumeError - 1.0 / 6.0) < 1e-12);
  }

  // One tetrahedron twice: its inner face is shared by three, its cube faces by two.
  {
    std::vector<Tet> bad = tets;
    bad.push_back(tets[1]);
    const ValidationReport r = ValidateMesh(points, bad, boundary);
    Print("duplicated", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.nonPositiveTets == 0);
    MYOMESH_CHECK(r.overusedFaces == 1);
    MYOMESH_CHECK(r.missingBoundaryFaces == 3);
    MYOMESH_CHECK(r.extraBoundaryFaces == 0);
    MYOMESH_CHECK(r.message.find("folded") != std::string::npos);
  }

  // A boundary face missing from the expected list: the mesh has a boundary face nobody asked for.
  {
    std::vector<Tri> fewer = boundary;
    fewer.erase(fewer.begin() + 4);
    const ValidationReport r = ValidateMesh(points, tets, fewer);
    Print("missing expected face", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.extraBoundaryFaces == 1);
    MYOMESH_CHECK(r.missingBoundaryFaces == 0);
    MYOMESH_CHECK(r.message.find("of tet 1 ") != std::string::npos);
  }

  // An expected face that is not a boundary face of the mesh: an interior face, and a face that is
  // no face at all.
  {
    std::vector<Tri> more = boundary;
    more.push_back({ 0, 3, 5 });
    const ValidationReport r = ValidateMesh(points, tets, more);
    Print("interior face expected", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.missingBoundaryFaces == 1);
    MYOMESH_CHECK(r.extraBoundaryFaces == 0);
    more.back() = { 0, 1, 7 };
    const ValidationReport s = ValidateMesh(points, tets, more);
    Print("extra face expected", s);
    MYOMESH_CHECK(!s.valid);
    MYOMESH_CHECK(s.missingBoundaryFaces == 1);
    MYOMESH_CHECK(s.extraBoundaryFaces == 0);
    // The same face listed twice cannot be matched by a single tetrahedron either.
    more.back() = boundary[0];
    const ValidationReport d = ValidateMesh(points, tets, more);
    MYOMESH_CHECK(!d.valid);
    MYOMESH_CHECK(d.missingBoundaryFaces == 1);
  }

  // A boundary face given inwards: the tetrahedron is on its outer side.
  {
    std::vector<Tri> turned = boundary;
    std::swap(turned[6][1], turned[6][2]);
    const ValidationReport r = ValidateMesh(points, tets, turned);
    Print("misoriented", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.misorientedBoundaryFaces == 1);
    MYOMESH_CHECK(r.missingBoundaryFaces == 0 && r.extraBoundaryFaces == 0);
  }

  // Every boundary face given inwards: no positive enclosed volume.
  {
    std::vector<Tri> inwards = boundary;
    for (Tri& f : inwards)
    {
      std::swap(f[1], f[2]);
    }
    const ValidationReport r = ValidateMesh(points, tets, inwards);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.misorientedBoundaryFaces == 12);
  }

  // Two positive tetrahedra folded over a shared face (both on the same side). The exposed faces
  // are all listed as the expected boundary, outwards for their own tetrahedron, so only the fold
  // check and the volume see the overlap.
  {
    const std::vector<Vec3> p{ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 0.1, 0.1, 2 } };
    const std::vector<Tet> folded{ { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
    const std::vector<Tri> exposed{ { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 1, 2, 4 }, { 0, 4, 2 },
      { 0, 1, 4 } };
    const ValidationReport r = ValidateMesh(p, folded, exposed);
    Print("folded", r);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.foldedFaces == 1);
    MYOMESH_CHECK(OnlyVolumeWrong(r));
    MYOMESH_CHECK(r.message.find("folded") != std::string::npos);
  }

  // An id out of range is reported, not read.
  {
    std::vector<Tet> bad = tets;
    bad[0][3] = 8;
    const ValidationReport r = ValidateMesh(points, bad, boundary);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.nonPositiveTets == 1);
    std::vector<Tri> badBoundary = boundary;
    badBoundary[0][0] = -1;
    const ValidationReport s = ValidateMesh(points, tets, badBoundary);
    MYOMESH_CHECK(!s.valid);
    MYOMESH_CHECK(s.missingBoundaryFaces >= 1);
  }

  // Empty mesh of a real shell: every face missing.
  {
    const ValidationReport r = ValidateMesh(points, {}, boundary);
    MYOMESH_CHECK(!r.valid);
    MYOMESH_CHECK(r.missingBoundaryFaces == 12);
  }

  // Flat to rounding: the staggered 8 x 30 LV's base ring held a tet of four ring points in the
  // plane z = 5, two of them an ulp below it. Exactly positive, so the checker above passes it;
  // its radius ratio (about 1e-36) is far below the threshold, so FirstFlatToRounding must not.
  {
    const double low = std::nextafter(5.0, 0.0);
    const std::vector<Vec3> ring{ { 4.731, 4.731, low }, { 0.0, 9.682, 5.0 }, { 6.847, 6.847, 5.0 },
      { 0.0, 6.69, low } };
    Tet flat{ 0, 1, 2, 3 };
    if (exact::Orient3D(ring[0], ring[1], ring[2], ring[3]) < 0)
    {
      std::swap(flat[0], flat[1]);
    }
    MYOMESH_CHECK(exact::Orient3D(ring[flat[0]], ring[flat[1]], ring[flat[2]], ring[flat[3]]) > 0);
    MYOMESH_CHECK(FirstFlatToRounding(ring, { flat }, 1e-12) == 0);
    // The cube's tets are not, whatever the threshold below their quality; one scaled to 1e-9 is
    // flat to a threshold above its radius ratio.
    MYOMESH_CHECK(FirstFlatToRounding(points, tets, 1e-12) == -1);
    MYOMESH_CHECK(FirstFlatToRounding(points, tets, 0.9) >= 0);
    std::vector<Vec3> thin = points;
    for (Vec3& p : thin)
    {
      p[2] *= 1e-9;
    }
    MYOMESH_CHECK(FirstFlatToRounding(thin, tets, 1e-12) == -1);
    MYOMESH_CHECK(FirstFlatToRounding(thin, tets, 1e-6) >= 0);
    // The volume tests alone (no radius ratio asked): a flat tet and an inverted one.
    const std::vector<Vec3> plane{ { 0, 0, 5 }, { 1, 0, 5 }, { 0, 1, 5 }, { 1, 1, 5 } };
    MYOMESH_CHECK(FirstFlatToRounding(plane, { Tet{ 0, 1, 2, 3 } }, 0.0) == 0);
    MYOMESH_CHECK(FirstFlatToRounding(points, { tets[1], Tet{ tets[0][1], tets[0][0], tets[0][2], tets[0][3] } }, 0.0) == 1);
    MYOMESH_CHECK(FirstFlatToRounding(points, tets, 0.0) == -1);
  }
  return MYOMESH_TEST_RESULT();
}
