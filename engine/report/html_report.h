// Moved to the public API: <glint/html_report.h> (the types <glint/compare.h> returns).
#pragma once

#include <glint/html_report.h>
