// Turns the user's two surfaces into the checked, oriented, closed boundary of the myocardium.
#pragma once

#include "Types.h"

#include <string>

namespace myomesh
{
// The closed boundary of the myocardium, ready for meshing.
struct Shell
{
  // Endocardial points first, then epicardial ones, exactly coincident points merged per surface.
  std::vector<Vec3> points;
  std::vector<PointLabel> pointLabels;
  // For each point: the id of (the first of) the input point(s) it came from, in its own surface.
  std::vector<Id> pointInputIds;
  Id numberOfEndocardialPoints = 0;

  // Every face oriented with its right-hand normal pointing out of the myocardium
  // (epicardium outwards, endocardium into the blood pool, base ring out through the valve plane).
  std::vector<Tri> faces;
  std::vector<FaceLabel> faceLabels;
  // For each face: the input triangle it is, in its own surface (-1 for base-ring faces).
  std::vector<Id> faceInputIds;

  bool open = false; // true when both surfaces had one boundary loop and a base ring was added
};

// Counts of what preparation changed, for the user's information.
struct PreparationStats
{
  Id mergedPoints = 0;       // input points dropped as exact duplicates
  Id flippedTriangles = 0;   // input triangles reoriented to agree with their surface
  Id baseRingTriangles = 0;
};

// Where the two walls come nearer to each other than `gap` times their triangles' size (the
// mesher's runs fail on most walls closer than about 1e-7 of it, though they are valid input):
// a sentence naming the spot in the user's ids, for the error of a failed mesh; empty when the
// walls are farther apart everywhere.
std::string DescribeCloseWalls(const Shell& shell, double gap);

// Checks and prepares. On failure returns false and `error` names what is wrong and where
// (surface, ids, coordinates); `shell` is then unspecified.
bool PrepareShell(const TriangleSurface& endocardium, const TriangleSurface& epicardium, Shell& shell,
  std::string& error, PreparationStats* stats = nullptr);
}
