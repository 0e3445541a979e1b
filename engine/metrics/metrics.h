// Moved to the public API: <glint/metrics.h> (the types <glint/compare.h> returns).
#pragma once

#include <glint/metrics.h>
