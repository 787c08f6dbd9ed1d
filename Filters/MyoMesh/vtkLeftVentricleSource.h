/**
 * @class   vtkLeftVentricleSource
 * @brief   idealised left-ventricle surfaces: output 0 the endocardium, output 1 the epicardium
 *
 * Shape TRUNCATED_ELLIPSOID (default) is the Land et al. 2015 benchmark ventricle, open at a flat
 * base: endocardium rs=7, rl=17 mm, epicardium rs=10, rl=20 mm, base plane z=5 mm, apex towards -z.
 * Shape ELLIPSOID gives two closed ellipsoids (the quadrics of the seed paper). Scale multiplies all
 * lengths (e.g. about 2.5 for a human-size ventricle).
 */
#ifndef vtkLeftVentricleSource_h
#define vtkLeftVentricleSource_h

#include "MyoMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MYOMESHFILTERS_EXPORT vtkLeftVentricleSource : public vtkPolyDataAlgorithm
{
public:
  static vtkLeftVentricleSource* New();
  vtkTypeMacro(vtkLeftVentricleSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShapeType
  {
    TRUNCATED_ELLIPSOID = 0,
    ELLIPSOID = 1
  };
  vtkSetClampMacro(Shape, int, TRUNCATED_ELLIPSOID, ELLIPSOID);
  vtkGetMacro(Shape, int);
  void SetShapeToTruncatedEllipsoid() { this->SetShape(TRUNCATED_ELLIPSOID); }
  void SetShapeToEllipsoid() { this->SetShape(ELLIPSOID); }

  ///@{
  /** Endocardial and epicardial radii in mm (short = rs, long = rl). */
  vtkSetMacro(EndocardialShortRadius, double);
  vtkGetMacro(EndocardialShortRadius, double);
  vtkSetMacro(EndocardialLongRadius, double);
  vtkGetMacro(EndocardialLongRadius, double);
  vtkSetMacro(EpicardialShortRadius, double);
  vtkGetMacro(EpicardialShortRadius, double);
  vtkSetMacro(EpicardialLongRadius, double);
  vtkGetMacro(EpicardialLongRadius, double);
  ///@}

  /** Height of the flat base (truncated shape only), mm. */
  vtkSetMacro(BaseHeight, double);
  vtkGetMacro(BaseHeight, double);

  /** Multiplies every length. */
  vtkSetClampMacro(Scale, double, 1e-9, 1e9);
  vtkGetMacro(Scale, double);

  ///@{
  /** Points around the long axis and rings (or latitude lines) from apex to base, per surface. */
  vtkSetClampMacro(EndocardialCircumferentialResolution, int, 3, 100000);
  vtkGetMacro(EndocardialCircumferentialResolution, int);
  vtkSetClampMacro(EndocardialLongitudinalResolution, int, 2, 100000);
  vtkGetMacro(EndocardialLongitudinalResolution, int);
  vtkSetClampMacro(EpicardialCircumferentialResolution, int, 3, 100000);
  vtkGetMacro(EpicardialCircumferentialResolution, int);
  vtkSetClampMacro(EpicardialLongitudinalResolution, int, 2, 100000);
  vtkGetMacro(EpicardialLongitudinalResolution, int);
  ///@}

  vtkPolyData* GetEndocardium() { return this->GetOutput(0); }
  vtkPolyData* GetEpicardium() { return this->GetOutput(1); }

protected:
  vtkLeftVentricleSource();
  ~vtkLeftVentricleSource() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Shape = TRUNCATED_ELLIPSOID;
  double EndocardialShortRadius = 7.0;
  double EndocardialLongRadius = 17.0;
  double EpicardialShortRadius = 10.0;
  double EpicardialLongRadius = 20.0;
  double BaseHeight = 5.0;
  double Scale = 1.0;
  int EndocardialCircumferentialResolution = 24;
  int EndocardialLongitudinalResolution = 10;
  int EpicardialCircumferentialResolution = 32;
  int EpicardialLongitudinalResolution = 12;

private:
  vtkLeftVentricleSource(const vtkLeftVentricleSource&) = delete;
  void operator=(const vtkLeftVentricleSource&) = delete;
};

#endif
