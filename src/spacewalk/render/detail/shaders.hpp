#pragma once
/// \file shaders.hpp
/// GLSL 3.30 core sources of the renderer (internal to render/). The view-transform prelude
/// is shared by every vertex shader so mesh, lines and tubes go through identical maths
/// (mirrored on the CPU in view.cpp).

namespace sw::render::glsl {

inline constexpr const char* kPrelude = R"(#version 330 core
uniform mat4 uRot[4];   // column blocks j of the first four frame rows: v += uRot[j]*(a_j - uOrig[j])
uniform vec4 uOrig[4];  // interest point P (minus the mesh centre), in blocks of four
uniform int uBlocks;    // ceil(N/4), 1..4
uniform int uPersp;     // 1: perspective from the 4D eye at w = -uEye4; 0: orthographic
uniform float uEye4;
uniform mat4 uView;     // projection volume -> eye
uniform mat4 uProj;     // eye -> clip
vec4 to_view4(vec4 a0, vec4 a1, vec4 a2, vec4 a3) {
  vec4 v = uRot[0] * (a0 - uOrig[0]);
  if (uBlocks > 1) v += uRot[1] * (a1 - uOrig[1]);
  if (uBlocks > 2) v += uRot[2] * (a2 - uOrig[2]);
  if (uBlocks > 3) v += uRot[3] * (a3 - uOrig[3]);
  return v;
}
vec4 rot4(vec4 a0, vec4 a1, vec4 a2, vec4 a3) {
  vec4 v = uRot[0] * a0;
  if (uBlocks > 1) v += uRot[1] * a1;
  if (uBlocks > 2) v += uRot[2] * a2;
  if (uBlocks > 3) v += uRot[3] * a3;
  return v;
}
float denom4(float w) { return max(uEye4 + w, 1e-3 * uEye4); }
vec3 project3(vec4 v) { return uPersp == 1 ? v.xyz * (uEye4 / denom4(v.w)) : v.xyz; }
// Jacobian of project3 at v applied to the tangent t (smooth shading through the projection).
vec3 dproject3(vec4 v, vec4 t) {
  if (uPersp == 0) return t.xyz;
  float d = denom4(v.w);
  return (uEye4 / d) * (t.xyz - v.xyz * (t.w / d));
}
)";

// Colour maps of the 4D depth (renderer.hpp, ColorMap; the CPU copy is depth_colormap()):
// 0 coolwarm (Moreland's perceptual diverging map, blue near -> red far), 1 viridis,
// 2 the plain blue-white-red of the paper's Figures 9-10.
inline constexpr const char* kColormap = R"(
uniform int uColorMap;
vec3 depth_colormap(float t) {
  t = clamp(t, 0.0, 1.0);
  if (uColorMap == 1) {
    vec3 c0 = vec3(0.267, 0.005, 0.329), c1 = vec3(0.229, 0.322, 0.546),
         c2 = vec3(0.128, 0.567, 0.551), c3 = vec3(0.369, 0.789, 0.383), c4 = vec3(0.993, 0.906, 0.144);
    float s = t * 4.0;
    return s < 1.0 ? mix(c0, c1, s) : s < 2.0 ? mix(c1, c2, s - 1.0)
         : s < 3.0 ? mix(c2, c3, s - 2.0) : mix(c3, c4, s - 3.0);
  }
  if (uColorMap == 2) {
    return t < 0.5 ? mix(vec3(0.1, 0.2, 1.0), vec3(1.0), t * 2.0)
                   : mix(vec3(1.0), vec3(1.0, 0.1, 0.1), t * 2.0 - 1.0);
  }
  vec3 c0 = vec3(0.230, 0.299, 0.754), c1 = vec3(0.552, 0.690, 0.996), c2 = vec3(0.866, 0.866, 0.866),
       c3 = vec3(0.957, 0.604, 0.482), c4 = vec3(0.706, 0.016, 0.150);
  float s = t * 4.0;
  return s < 1.0 ? mix(c0, c1, s) : s < 2.0 ? mix(c1, c2, s - 1.0)
       : s < 3.0 ? mix(c2, c3, s - 2.0) : mix(c3, c4, s - 3.0);
}
)";

inline constexpr const char* kMeshVS = R"(
layout(location = 0) in vec4 aP0;
layout(location = 1) in vec4 aP1;
layout(location = 2) in vec4 aP2;
layout(location = 3) in vec4 aP3;
layout(location = 4) in vec4 aU0;
layout(location = 5) in vec4 aU1;
layout(location = 6) in vec4 aU2;
layout(location = 7) in vec4 aU3;
layout(location = 8) in vec4 aV0;
layout(location = 9) in vec4 aV1;
layout(location = 10) in vec4 aV2;
layout(location = 11) in vec4 aV3;
layout(location = 12) in vec4 aColor;
uniform int uSmooth;
out vec3 vEye;
out vec3 vNormal;
out vec4 vColor;
out float vDepth;
out float vDist;
void main() {
  vec4 v = to_view4(aP0, aP1, aP2, aP3);
  vec4 e = uView * vec4(project3(v), 1.0);
  vEye = e.xyz;
  gl_Position = uProj * e;
  vDepth = v.w;
  vDist = length(v);
  vColor = aColor;
  vNormal = vec3(0.0, 0.0, 1.0);
  if (uSmooth == 1) {
    vec3 a = mat3(uView) * dproject3(v, rot4(aU0, aU1, aU2, aU3));
    vec3 b = mat3(uView) * dproject3(v, rot4(aV0, aV1, aV2, aV3));
    vNormal = cross(a, b);
  }
}
)";

// Per-corner normals made consistent with their triangle: a tangent plane's normal has no
// sign (one-sided surfaces, N-D tangent planes from eigenvectors), so each corner's normal is
// turned to the side of the triangle's own normal before interpolation; otherwise corners of
// opposite sign interpolate through zero and draw dark seams.
inline constexpr const char* kMeshGS = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 vEye[];
in vec3 vNormal[];
in vec4 vColor[];
in float vDepth[];
in float vDist[];
out vec3 fEye;
out vec3 fNormal;
out vec4 fColor;
out float fDepth;
out float fDist;
void main() {
  vec3 fn = cross(vEye[1] - vEye[0], vEye[2] - vEye[0]);
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    gl_PrimitiveID = gl_PrimitiveIDIn;
    fEye = vEye[i];
    fNormal = dot(vNormal[i], fn) < 0.0 ? -vNormal[i] : vNormal[i];
    fColor = vColor[i];
    fDepth = vDepth[i];
    fDist = vDist[i];
    EmitVertex();
  }
  EndPrimitive();
}
)";

inline constexpr const char* kMeshFS = R"(
in vec3 fEye;
in vec3 fNormal;
in vec4 fColor;
in float fDepth;
in float fDist;
uniform int uSmooth;
uniform int uDepthColor;
uniform int uVertexColor;
uniform int uSimplexColor;
uniform int uPrimDiv;
uniform int uPrimStride;  // decimated index buffer: simplex = (primitive / div) * stride
uniform samplerBuffer uSimplexColors;
uniform vec4 uColor;
uniform float uOpacity;
uniform float uFade;       // > 0: fade out beyond this view distance (3-manifolds near the walker)
uniform vec2 uDepthRange;  // w of blue, w of red
uniform int uOit;          // weighted blended order-independent transparency pass
uniform float uOitDepth;   // eye distance of the object's centre (the weight's depth unit)
layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oWeight;
void main() {
  vec3 n = cross(dFdx(fEye), dFdy(fEye));
  if (uSmooth == 1 && dot(fNormal, fNormal) > 1e-30) n = fNormal;
  n = dot(n, n) > 1e-30 ? normalize(n) : vec3(0.0, 0.0, 1.0);
  vec4 base = uColor;
  if (uVertexColor == 1) base = fColor;
  if (uSimplexColor == 1) base = texelFetch(uSimplexColors, (gl_PrimitiveID / uPrimDiv) * uPrimStride);
  if (uDepthColor == 1)
    base.rgb = depth_colormap((fDepth - uDepthRange.x) / max(uDepthRange.y - uDepthRange.x, 1e-20));
  vec3 to_eye = normalize(-fEye);
  float diff = abs(dot(n, to_eye));  // two-sided headlight: one-sided surfaces have no back
  float spec = pow(diff, 48.0) * 0.22;
  float a = base.a * uOpacity;
  if (uFade > 0.0) a *= 1.0 - smoothstep(0.55 * uFade, uFade, fDist);
  if (a < 0.003) discard;
  vec3 rgb = base.rgb * (0.30 + 0.70 * diff) + vec3(spec);
  if (uOit == 1) {
    // McGuire & Bavoil 2013: premultiplied colour and coverage summed with a weight that
    // falls off with depth; the revealage (product of 1 - a) goes into the alpha channel.
    float z = length(fEye) / max(uOitDepth, 1e-20);
    // Bounded so that thousands of layers still fit half floats (max 65504).
    float w = a * clamp(1.0 / (1e-5 + pow(z, 4.0)), 0.05, 20.0);
    oColor = vec4(rgb * w, a);
    oWeight = vec4(w, 0.0, 0.0, 0.0);
  } else {
    oColor = vec4(rgb, a);
    oWeight = vec4(0.0);
  }
}
)";

// Full-screen composite of the transparency pass: mean colour of the weighted layers over
// what is already drawn, with coverage 1 - revealage.
inline constexpr const char* kOitVS = R"(#version 330 core
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kOitFS = R"(#version 330 core
uniform sampler2D uAccum;
uniform sampler2D uWeight;
uniform ivec2 uOrigin;  // the viewport's lower-left corner in the target
out vec4 oColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy) - uOrigin;
  vec4 acc = texelFetch(uAccum, p, 0);
  float wsum = texelFetch(uWeight, p, 0).r;
  if (acc.a >= 0.9999 || wsum <= 0.0) discard;
  oColor = vec4(acc.rgb / max(wsum, 1e-5), 1.0 - acc.a);
}
)";

inline constexpr const char* kLineVS = R"(
layout(location = 0) in vec4 aP0;
layout(location = 1) in vec4 aP1;
layout(location = 2) in vec4 aP2;
layout(location = 3) in vec4 aP3;
layout(location = 12) in vec4 aColor;
uniform float uLift;  // move toward the 3D eye by this much (tubes ride above their surface)
out vec4 gColor;
out float gDepth;
void main() {
  vec4 v = to_view4(aP0, aP1, aP2, aP3);
  vec4 e = uView * vec4(project3(v), 1.0);
  float d = length(e.xyz);
  if (uLift > 0.0 && d > 1e-20) e.xyz *= max(d - uLift, 0.5 * d) / d;
  gl_Position = uProj * e;
  gColor = aColor;
  gDepth = v.w;
}
)";

// Lines become screen-aligned quads of a fixed pixel width (core profile has no wide lines);
// the `across` coordinate lets the fragment shader shade them as tubes.
inline constexpr const char* kLineGS = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 uViewportSize;
uniform float uWidth;
in vec4 gColor[];
in float gDepth[];
out vec4 fColor;
out float fAcross;
out float fDepth;
void emit(vec4 p, vec2 off, float across, int i) {
  gl_Position = vec4(p.xy + off * p.w / (0.5 * uViewportSize), p.z, p.w);
  fColor = gColor[i];
  fAcross = across;
  fDepth = gDepth[i];
  EmitVertex();
}
void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;
  vec2 s0 = p0.xy / p0.w * 0.5 * uViewportSize, s1 = p1.xy / p1.w * 0.5 * uViewportSize;
  vec2 d = s1 - s0;
  d = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x) * (0.5 * uWidth);
  vec2 e = d * (0.5 * uWidth);  // overlap at joints
  emit(p0, -n - e, -1.0, 0);
  emit(p0, n - e, 1.0, 0);
  emit(p1, -n + e, -1.0, 1);
  emit(p1, n + e, 1.0, 1);
  EndPrimitive();
}
)";

inline constexpr const char* kLineFS = R"(
in vec4 fColor;
in float fAcross;
in float fDepth;
uniform int uTube;
uniform int uDepthColor;
uniform vec2 uDepthRange;
uniform vec4 uColor;
uniform int uVertexColor;
uniform float uAlpha;  // x-ray pass: occluded parts drawn again at this opacity
out vec4 oColor;
void main() {
  vec4 c = uVertexColor == 1 ? fColor : uColor;
  if (uDepthColor == 1)
    c.rgb = depth_colormap((fDepth - uDepthRange.x) / max(uDepthRange.y - uDepthRange.x, 1e-20));
  if (uTube == 1) {
    float z = sqrt(max(1.0 - fAcross * fAcross, 0.0));  // cylinder normal facing the eye
    c.rgb = c.rgb * (0.25 + 0.75 * z) + vec3(pow(z, 24.0) * 0.35);
  }
  oColor = vec4(c.rgb, c.a * uAlpha);
}
)";

inline constexpr const char* kOverlayVS = R"(#version 330 core
layout(location = 0) in vec2 aPos;   // pixels, origin top-left
layout(location = 1) in vec4 aColor;
layout(location = 2) in vec2 aUv;    // glyph atlas coordinates; u < 0: solid colour
uniform vec2 uViewportSize;
out vec4 vColor;
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = vec4(aPos.x / uViewportSize.x * 2.0 - 1.0, 1.0 - aPos.y / uViewportSize.y * 2.0, 0.0, 1.0);
  vColor = aColor;
}
)";

inline constexpr const char* kOverlayFS = R"(#version 330 core
in vec4 vColor;
in vec2 vUv;
uniform sampler2D uGlyphs;
out vec4 oColor;
void main() {
  float cover = vUv.x < 0.0 ? 1.0 : texture(uGlyphs, vUv).r;
  oColor = vec4(vColor.rgb, vColor.a * cover);
}
)";

}  // namespace sw::render::glsl
