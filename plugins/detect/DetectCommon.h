#pragma once
// Shared by the blocks of the detect plug-in.

#include <initializer_list>
#include <opencv2/core.hpp>
#include <string>

#include "logicnet/Block.h"
#include "logicnet/Checks.h"  // the input checks: requireImage, requireDepth, optionalMask, ...
