// Moved to the public API: <glint/diff_policy.h> (the types <glint/compare.h> returns).
#pragma once

#include <glint/diff_policy.h>
