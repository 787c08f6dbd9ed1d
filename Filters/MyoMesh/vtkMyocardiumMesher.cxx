#include "vtkMyocardiumMesher.h"
