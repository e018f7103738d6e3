// SPDX-License-Identifier: MIT
// The one include for GL ES 3.0 declarations inside the runtime.
#pragma once

#include <GLES3/gl3.h>
