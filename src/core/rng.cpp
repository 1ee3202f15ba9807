// Rng is header-only; this unit keeps gliders_core a real archive until the other core parts land.
#include "gliders/core/rng.h"
