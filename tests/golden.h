// Golden-image checks for the project's own tests, in the spirit of Filament's renderdiff:
//
//   EXPECT_IMAGE_MATCHES(image, "golden.specular_highlight.phong", policy);
//
// - The golden is tests/golden/<name>.png, with a sidecar <name>.json recording the Mesa version,
//   CPU and LP_NATIVE_VECTOR_WIDTH that made it. A name may start with a subfolder
//   ("gltf_lights/golden.LightsPoint.khr-pbr-neutral"): tests/golden itself holds only the lecture
//   suite's goldens (glint check reports any other PNG there as an orphan).
// - The actual image is always written to <build>/test-output/golden/<name>.actual.png, and on a
//   mismatch a heat map to <name>.diff.png, for a person to look at.
// - GLINT_UPDATE_GOLDENS=1 promotes the actual image to golden (after a person has looked at it).
//   It never happens by itself, and never when CI is set: a missing golden is a failure.
#pragma once

#include "metrics/diff_policy.h"

#include <glint/image.h>

#include <gtest/gtest.h>

#include <string>

namespace glint::test {

::testing::AssertionResult image_matches(const Image8& actual, const std::string& name, const DiffPolicy& policy);

} // namespace glint::test

#define EXPECT_IMAGE_MATCHES(image, name, policy) EXPECT_TRUE(::glint::test::image_matches((image), (name), (policy)))
