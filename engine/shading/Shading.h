#pragma once
// Everything in nacre::shading: the CPU twins of the shader include files (shaders/include/*.glsl).
// docs/shading.md documents every formula and constant.

#include "shading/Brdf.h"
#include "shading/BrdfTerms.h"
#include "shading/ColorSpace.h"
#include "shading/Constants.h"
#include "shading/Ibl.h"
#include "shading/Lights.h"
#include "shading/MaterialInputs.h"
#include "shading/NormalEncoding.h"
#include "shading/ShIrradiance.h"
#include "shading/Tonemap.h"
#include "shading/Vectors.h"
