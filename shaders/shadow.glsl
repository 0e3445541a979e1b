// Shadow-map lookup: the visibility of a light at a surface point, from the light's layers of one
// depth array. Another engine can include this file as is (with glint_shared.h beside it); it
// declares no bindings: the caller passes the array and the layer's GlintShadowLayer.
//
// The rule (engine/model/shadow_maps.h has it in full; its C++ twin is there too):
//   d = P's depth along the layer's axis, t = the texel footprint at that depth,
//   lit(texel) = stored depth >= d - t * (bias + slope_bias * min(tan(angle(N, L)), 10)),
// filtered: none (P's texel), pcf (3x3 box), smooth (4x4 tent: three bilinear taps per axis).
// Depths are read with texelFetch and compared here, not by a compare sampler, so every device
// and the C++ twin make the same comparisons at the same texels.
#ifndef GLINT_SHADOW_GLSL
#define GLINT_SHADOW_GLSL

#include "glint_shared.h"

// The layer of a light's first `count` layers that holds P: a cube (6) picks the face of the
// largest component of P - the cube's eye (ties to x, then y); otherwise its one layer.
uint glint_shadow_layer(uint first, uint count, vec3 P, vec3 eye) {
    if (count != 6u) return first;
    vec3 d = P - eye;
    vec3 a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return first + (d.x >= 0.0 ? 0u : 1u);
    if (a.y >= a.z) return first + (d.y >= 0.0 ? 2u : 3u);
    return first + (d.z >= 0.0 ? 4u : 5u);
}

// Stored depth ([0,1] z) -> depth along the layer's axis.
float glint_linear_shadow_depth(GlintShadowLayer s, float z) {
    float n = s.params.x, f = s.params.y;
    return s.params.w > 0.5 ? n + z * (f - n) : n * f / (f - z * (f - n));
}

float glint_shadow_lit(sampler2DArray maps, GlintShadowLayer s, uint layer, ivec2 texel, int res, float reference) {
    ivec2 t = clamp(texel, ivec2(0), ivec2(res - 1));
    return glint_linear_shadow_depth(s, texelFetch(maps, ivec3(t, int(layer)), 0).r) >= reference ? 1.0 : 0.0;
}

// Visibility in [0,1]. settings = (bias, slope_bias, resolution, unused); filter_kind = GLINT_SHADOW_*.
float glint_shadow_visibility(sampler2DArray maps, GlintShadowLayer s, uint layer, vec3 P, vec3 N, vec3 L,
                              vec4 settings, uint filter_kind) {
    vec4 c = s.view_proj * vec4(P, 1.0);
    if (c.w <= 0.0) return 1.0;
    int res = int(settings.z);
    float depth = glint_linear_shadow_depth(s, c.z / c.w);
    vec2 uv = (c.xy / c.w * 0.5 + 0.5) * settings.z;
    float texel = s.params.z * (s.params.w > 0.5 ? 1.0 : depth);
    float ndl = max(dot(N, L), 1e-6);
    float tan_nl = min(sqrt(max(1.0 - ndl * ndl, 0.0)) / ndl, 10.0);
    float reference = depth - texel * (settings.x + settings.y * tan_nl);
    if (filter_kind == GLINT_SHADOW_NONE) return glint_shadow_lit(maps, s, layer, ivec2(floor(uv)), res, reference);
    if (filter_kind == GLINT_SHADOW_PCF) {
        ivec2 base = ivec2(floor(uv));
        float sum = 0.0;
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) sum += glint_shadow_lit(maps, s, layer, base + ivec2(i, j), res, reference);
        return sum / 9.0;
    }
    // smooth: weights (1-f, 1, 1, f) per axis over 4 texels.
    vec2 st = uv - 0.5;
    ivec2 base = ivec2(floor(st)) - 1;
    vec2 f = st - floor(st);
    float wx[4] = float[4](1.0 - f.x, 1.0, 1.0, f.x);
    float wy[4] = float[4](1.0 - f.y, 1.0, 1.0, f.y);
    float sum = 0.0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            sum += wx[i] * wy[j] * glint_shadow_lit(maps, s, layer, base + ivec2(i, j), res, reference);
    return sum / 9.0;
}

#endif
