// The engine's shader constants, shared by its C++ (engine/render/engine_shared.h) and its GLSL like the
// module's common/slc_shared.glsl, but not part of the module: a host keeps its own numbers to itself.
// Valid GLSL 4.50 and C++17 at once (same rules as slc_shared.glsl).
#ifndef ENGINE_SHARED_GLSL
#define ENGINE_SHARED_GLSL

// Work-group size of every engine compute pass: ENGINE_GROUP × ENGINE_GROUP pixels.
const int ENGINE_GROUP = 8;

// The camera's depth (the G-buffer's): reversed Z under glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) into a
// 32-bit float depth buffer, so precision holds for any znear (GL's default kept 1 − znear/z: a znear of
// 1e-7 made every depth 1.0). Window depth is NDC z, 1 at the near plane and 0 at the far plane; the
// background keeps the clear value. The light's shadow map and RSM keep GL's default.
const float ENGINE_DEPTH_BACKGROUND = 0.0;

// Mesh vertex attributes (engine_mesh.vert).
const int ENGINE_LOCATION_POSITION = 0;
const int ENGINE_LOCATION_NORMAL = 1;
const int ENGINE_LOCATION_UV = 2;
const int ENGINE_LOCATION_TANGENT = 3;
const int ENGINE_LOCATION_COLOR = 4;  // glTF COLOR_0, multiplies the base colour
const int ENGINE_LOCATION_UV1 = 5;    // glTF TEXCOORD_1

// Material textures of the G-buffer, shadow and RSM passes (engine_surface.frag), at units 0..3.
const int ENGINE_UNIT_BASE_COLOR = 0;
const int ENGINE_UNIT_METALLIC_ROUGHNESS = 1;
const int ENGINE_UNIT_NORMAL_MAP = 2;
const int ENGINE_UNIT_EMISSIVE = 3;

// Direct light (engine_direct.comp).
const int ENGINE_UNIT_GBUFFER_NORMAL = 0;
const int ENGINE_UNIT_GBUFFER_BASE = 1;
const int ENGINE_UNIT_GBUFFER_EMISSIVE = 2;
const int ENGINE_UNIT_GBUFFER_DEPTH = 3;
const int ENGINE_UNIT_SHADOW_MAP = 4;
const int ENGINE_IMAGE_DIRECT = 0;

// Composite (engine_composite.comp): direct + (ρ/π)·E.
const int ENGINE_UNIT_COMPOSITE_DIRECT = 0;
const int ENGINE_UNIT_COMPOSITE_IRRADIANCE = 1;
const int ENGINE_UNIT_COMPOSITE_BASE = 2;
const int ENGINE_UNIT_COMPOSITE_SPECULAR = 3;  // L_s (slc::Settings::glossyReceivers)
const int ENGINE_IMAGE_FINAL = 0;
const int ENGINE_IMAGE_INDIRECT = 1;

// Tonemap and debug views (engine_tonemap.comp, engine_view.comp): one source, one RGBA8 target.
const int ENGINE_UNIT_SOURCE = 0;
const int ENGINE_IMAGE_DISPLAY = 0;

#endif  // ENGINE_SHARED_GLSL
