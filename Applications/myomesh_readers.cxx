// The readers myomesh needs only for some files: STL and OBJ (VTK::IOGeometry), PLY and the
// MetaImage, NRRD and NIfTI images (VTK::IOImage). myomesh loads this module when a file needs
// it: IOGeometry alone brings RenderingCore and FiltersHybrid, 17 MB of resident pages at start
// on every run, a third of what a small case's run then peaks at (measured on `myomesh --help`).
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNrrdReader.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkSTLReader.h"

#include <cstring>
#include <utility>

namespace
{
template <typename Reader>
vtkAlgorithm* NewWithFile(const char* path)
{
  Reader* reader = Reader::New();
  reader->SetFileName(path);
  return reader;
}
}

extern "C"
{
  // A new reader for `kind` ("stl", "ply", "obj", "mha", "nrrd", "nifti"), its file name set, or
  // null for an unknown kind. The caller owns the reference.
  __attribute__((visibility("default"))) vtkAlgorithm* myomesh_new_reader(
    const char* kind, const char* path)
  {
    static const std::pair<const char*, vtkAlgorithm* (*)(const char*)> readers[] = {
      { "stl", &NewWithFile<vtkSTLReader> }, { "ply", &NewWithFile<vtkPLYReader> },
      { "obj", &NewWithFile<vtkOBJReader> }, { "mha", &NewWithFile<vtkMetaImageReader> },
      { "nrrd", &NewWithFile<vtkNrrdReader> }, { "nifti", &NewWithFile<vtkNIFTIImageReader> }
    };
    for (const auto& [name, make] : readers)
    {
      if (std::strcmp(kind, name) == 0)
        return make(path);
    }
    return nullptr;
  }

  // The version it was built as, which myomesh checks against its own.
  __attribute__((visibility("default"))) const char* myomesh_readers_version()
  {
    return MYOMESH_VERSION;
  }

  // The sform (else the qform) of a NIfTI reader that has read its file, row-major, in m; false
  // when it has neither.
  __attribute__((visibility("default"))) bool myomesh_nifti_matrix(vtkAlgorithm* reader, double m[16])
  {
    auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader);
    vtkMatrix4x4* matrix =
      !nifti ? nullptr : (nifti->GetSFormMatrix() ? nifti->GetSFormMatrix() : nifti->GetQFormMatrix());
    if (!matrix)
      return false;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        m[4 * i + j] = matrix->GetElement(i, j);
    return true;
  }
}
