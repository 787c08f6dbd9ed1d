#include "vtkLeftVentricleSource.h"
