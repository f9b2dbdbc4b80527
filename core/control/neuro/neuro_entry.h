// The neuro-contouring controller of seed 000 as the contour-controller registry
// lists it (core/control/contour_registry.cpp): ModelDesc "neuro" and its factory.
#pragma once

#include "control/contour_controller.h"

namespace cl {

const ModelDesc& neuroDesc();
const ContourControllerEntry& neuroControllerEntry();

}  // namespace cl
