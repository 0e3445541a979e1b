// Area lights as distributed point lights (the lecture's "distributed light sources").
#pragma once

#include <glint/scene.h>

#include <vector>

namespace glint {

// Positions of the point samples that stand for an area light. Each sample gets 1/N of the
// light's colours (the caller divides). `override_count` > 0 replaces the light's own count.
// Patterns:
// - grid: centres of a nu x nv grid of equal cells (rect), equal-length segments (line), or the
//   grid's cell centres mapped to the disk by Shirley-Chiu's concentric map (disk);
// - corners: corner-inclusive grid, POV-Ray's placement: corners at center +- u/2 +- v/2; an axis
//   with one sample sits at the centre;
// - low_discrepancy: the first N points of the 2-D R2 sequence (Roberts 2018), deterministic.
// An override count N on a rect grid keeps the light's aspect: nu = max(1, round(sqrt(N*|u|/|v|)))
// and nv = max(1, round(N/nu)); line and low_discrepancy use N exactly.
std::vector<dvec3> area_light_samples(const Light& light, int override_count = 0);

// Number of samples area_light_samples returns, without making them.
// The light with its own sample counts set so that it gives what an override of n would (per-light
// choices of `--quality auto`).
Light with_sample_count(const Light& light, int n);

int area_light_sample_count(const Light& light, int override_count = 0);

} // namespace glint
