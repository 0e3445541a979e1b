// Layouts and constants shared by GLSL and C++. Both sides include this file; C++ mirrors each
// struct with static_asserts (engine/render/gpu_types.h) so layout drift fails the build.
// Every struct is std430 and made of vec4s only, so std430 and C++ agree without padding rules.
#ifndef GLINT_SHARED_H
#define GLINT_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>
namespace glint::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#define GLINT_CONST inline constexpr
#else
#define GLINT_CONST const
#endif

// Light kinds as the shader sees them. Area lights arrive as GLINT_LIGHT_POINT samples.
GLINT_CONST uint GLINT_LIGHT_DIRECTIONAL = 0u;
GLINT_CONST uint GLINT_LIGHT_POINT = 1u;
GLINT_CONST uint GLINT_LIGHT_SPOT = 2u;

// Spot falloff forms (GlintLight.spot.w).
GLINT_CONST float GLINT_SPOT_GL = 0.0;     // max(dot(-L,S),0)^exponent inside the cutoff cone
GLINT_CONST float GLINT_SPOT_SMOOTH = 1.0; // KHR_lights_punctual ramp between outer and inner cones

// Distance below which a positional light counts as touching the surface: D is clamped to it for
// attenuation (so 1/(cD^2) stays finite in float), and L falls back to N when the light sits on
// the point. Scene units.
GLINT_CONST float GLINT_MIN_LIGHT_DISTANCE = 1e-4;

// One light. Colours carry the light's share already (area samples: colour / N).
struct GlintLight {
    vec4 position;    // xyz world position (point, spot); w unused
    vec4 direction;   // xyz unit direction the light travels (directional, spot axis); w unused
    vec4 ambient;     // rgb Ia; a unused
    vec4 diffuse;     // rgb Id
    vec4 specular;    // rgb Is
    vec4 attenuation; // a, b, c of 1/(a + bD + cD^2); w = range (0: no range window)
    vec4 spot;        // x = cos(cutoff) (-1: no cone), y = exponent,
                      // z = smooth ramp scale, w = form; smooth: factor = clamp(cd*z + offset)^2
    vec4 spot2;       // x = smooth ramp offset; y = first shadow layer (< 0: casts no shadow),
                      // z = its shadow layers (1, or 6 for a cube); w unused
};

// One layer of the shadow-map array (shadow.glsl; engine/model/shadow_maps.h).
struct GlintShadowLayer {
    mat4 view_proj; // world -> the layer's clip space; texel (0,0) at clip (-1,-1)
    vec4 params;    // x = near, y = far (along the layer's axis), z = texel scale, w = 1: orthographic
    vec4 eye;       // xyz: a perspective layer's eye (a cube's faces share it); w unused
};

struct GlintMaterial {
    vec4 ka; // rgb; a unused
    vec4 kd; // rgb
    vec4 ks; // rgb
    vec4 ke; // rgb emission; a = shininess n
};

// A material's surface inputs (glTF textures, alpha mask, sidedness), read only by the variants
// with GLINT_SC_SURFACE = 1. The textures themselves are bound per draw (set GLINT_SET_TEXTURES;
// draws are split by material), a white texel for a material without one.
struct GlintSurface {
    vec4 base_u;     // base-colour texture: u' = dot(xyz, (u, v, 1)) (KHR_texture_transform's row 0)
    vec4 base_v;     // v' = dot(xyz, (u, v, 1)); base_v.w = texcoord set (0 or 1); base_u.w unused
    vec4 emissive_u; // the same for the emissive texture
    vec4 emissive_v;
    vec4 flags; // x = alpha factor, y = alpha cutoff (< 0: no mask), z = GLINT_SIDES_*; w unused
};

// GlintSurface.flags.z: how a material treats back faces.
GLINT_CONST float GLINT_SIDES_SCENE = 0.0;     // as the scene says (drawn; flipped when two-sided)
GLINT_CONST float GLINT_SIDES_CULL = 1.0;      // glTF doubleSided = false: back faces discarded
GLINT_CONST float GLINT_SIDES_TWO_SIDED = 2.0; // glTF doubleSided = true: drawn, normal flipped

// Per-frame constants (push constants, 128 bytes at most on every device).
struct GlintFrame {
    mat4 view_proj;      // world -> clip
    vec4 eye;            // xyz world eye position (local viewer)
    vec4 view_dir;       // xyz unit vector toward the viewer for the infinite viewer (eye +Z in world)
    vec4 global_ambient; // rgb Ia_global; a unused
    vec4 shadow;         // x = bias, y = slope bias (texels), z = map resolution; w unused
};

// GLINT_SC_SHADOW_FILTER: 0 compiles no shadow code at all (a scene without shadows).
GLINT_CONST uint GLINT_SHADOW_OFF = 0u;
GLINT_CONST uint GLINT_SHADOW_NONE = 1u;   // one texel
GLINT_CONST uint GLINT_SHADOW_PCF = 2u;    // 3x3 box
GLINT_CONST uint GLINT_SHADOW_SMOOTH = 3u; // 4x4 tent

// Specialization constant ids (the variant's counts and switches; see render/variant_key.h).
GLINT_CONST uint GLINT_SC_DIRECTIONAL_COUNT = 0u;
GLINT_CONST uint GLINT_SC_POINT_COUNT = 1u; // point lights and area samples
GLINT_CONST uint GLINT_SC_SPOT_COUNT = 2u;
GLINT_CONST uint GLINT_SC_BLINN = 3u; // 1: (N.H)^n, 0: (R.V)^n
GLINT_CONST uint GLINT_SC_INFINITE_VIEWER = 4u;
GLINT_CONST uint GLINT_SC_TWO_SIDED = 5u;
GLINT_CONST uint GLINT_SC_SPECULAR = 6u;     // 0 drops the specular term (textbook Gouraud)
GLINT_CONST uint GLINT_SC_CLAMP_VERTEX = 7u; // 1: clamp per-vertex colours (GL) before interpolation
// Where the lights live and what each of the first 32 is, so that the unrolled loops read them as
// constants and drop the branches a light does not take (llvmpipe runs both sides of every branch
// under a mask, and loads a storage buffer lane by lane; a uniform buffer at a constant offset is
// one scalar load).
GLINT_CONST uint GLINT_SC_LIGHTS_IN_UNIFORM = 8u; // 1: lights in the uniform buffer, 0: in the storage buffer
GLINT_CONST uint GLINT_SC_LIGHT_CAPACITY = 9u;    // the uniform buffer's array length (>= 1)
GLINT_CONST uint GLINT_SC_RANGE_MASK = 10u;       // bit i: light i has a range window (i < 32)
GLINT_CONST uint GLINT_SC_SMOOTH_MASK = 11u;      // bit i: light i is a smooth (KHR) spot (i < 32)
GLINT_CONST uint GLINT_SC_TINTED = 12u;           // 1: vertex colours tint ka and kd (0: all white)
// 1: the drawn materials have textures or alpha masks, or differ in their sides (glTF); 0: none
// of that code runs (the texture and surface bindings are still declared, and bound to defaults).
// Sides that all drawn materials share are pipeline state (culling, GLINT_SC_TWO_SIDED).
GLINT_CONST uint GLINT_SC_SURFACE = 13u;
GLINT_CONST uint GLINT_SC_SHADOW_FILTER = 14u; // GLINT_SHADOW_*
GLINT_CONST uint GLINT_SC_SHADOW_MASK = 15u;   // bit i: light i casts a shadow (i < 32)
GLINT_CONST uint GLINT_SC_MASKED_LIGHTS = 32u; // lights past this index are classified at run time
// The output transform (shaders/output_transform.glsl): exposure, tone map, then the clamp to
// [0,1] unless the target keeps HDR values. Ids from 16 up, apart from the scene's switches above.
GLINT_CONST uint GLINT_SC_TONE_MAP = 16u;       // GLINT_TONE_MAP_*
GLINT_CONST uint GLINT_SC_EXPOSURE_SCALE = 17u; // float 2^EV, multiplies the colour first (1: 0 EV)
GLINT_CONST uint GLINT_SC_HDR = 18u;            // 1: no clamp (float target for EXR/PFM), 0: clamp to [0,1]

// Tone map operators (shaders/tone_map.glsl, engine/model/tone_map.h).
GLINT_CONST uint GLINT_TONE_MAP_NONE = 0u;            // identity
GLINT_CONST uint GLINT_TONE_MAP_KHR_PBR_NEUTRAL = 1u; // Khronos PBR Neutral (the glTF Sample Viewer's default)
GLINT_CONST uint GLINT_TONE_MAP_ACES = 2u;            // ACES RRT+ODT, Stephen Hill's fit

// Descriptor bindings (set 0).
GLINT_CONST uint GLINT_BINDING_LIGHTS = 0u;
GLINT_CONST uint GLINT_BINDING_MATERIALS = 1u;
GLINT_CONST uint GLINT_BINDING_LIGHTS_UNIFORM = 2u; // the same lights as a uniform buffer, when they fit
GLINT_CONST uint GLINT_BINDING_SURFACES = 3u;       // GlintSurface per material
GLINT_CONST uint GLINT_BINDING_SHADOW_MAPS = 4u;    // sampler2DArray of depths (1x1 without shadows)
GLINT_CONST uint GLINT_BINDING_SHADOW_LAYERS = 5u;  // GlintShadowLayer per layer
// Set 1: the textures of the material a draw draws (combined image samplers).
GLINT_CONST uint GLINT_SET_TEXTURES = 1u;
GLINT_CONST uint GLINT_BINDING_BASE_TEXTURE = 0u;
GLINT_CONST uint GLINT_BINDING_EMISSIVE_TEXTURE = 1u;

#ifdef __cplusplus
#undef GLINT_CONST
} // namespace glint::gpu
#endif

#endif
