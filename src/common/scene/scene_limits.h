// The limits every scene source (JSON, Tachyon, the command line) checks against, so that the
// same image is accepted or refused whichever way its size is given.
#pragma once

// kMaxImageSide and kMaxImagePixels live with the file-size limits, in the base layer, because
// an image read from a file (--reference) is held to the same limits.
#include "common/base/input_limits.h"
