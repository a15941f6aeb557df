#pragma once
/// \file shaders.hpp
/// GLSL sources of the renderer, one source per stage for every target: they carry no
/// #version line, and a short prelude is put before them for the context they run in —
/// desktop OpenGL 3.3 core (the viewer, EGL headless) or OpenGL ES 3.0 / WebGL2 (the browser,
/// through emscripten). The view transform (kView) is shared by the mesh and line vertex
/// shaders, so surfaces, curves, paths and tubes go through identical maths (mirrored on the
/// CPU in view.cpp).
///
/// The rules the sources and the renderer's GL calls follow, so that WebGL2 runs them:
///  - no geometry shaders: a triangle's corners are drawn with glDrawArrays and each corner
///    fetches its triangle's record (three vertex indices and the simplex index) from a 2D
///    integer texture by gl_VertexID / 3; a line segment is two triangles (six corners) whose
///    vertex shader places the corners of a screen-aligned quad itself;
///  - no buffer textures, no gl_PrimitiveID: per-point and per-simplex data (coordinates in
///    vec4 blocks, tangent planes, colours, triangle and segment records) live in 2D RGBA32F /
///    RGBA32I textures of a fixed width, read with texelFetch (detail::DataTexture);
///  - no vertex attributes but the overlay's, so no divisor or attribute-0 rules apply; one
///    element array (a flat surface's vertices, gl_VertexID then being the vertex), bound to
///    no other target, as WebGL2 demands; no primitive restart;
///  - float textures are sampled only with texelFetch (not filterable in WebGL2); the
///    transparency targets (RGBA16F, R16F) need EXT_color_buffer_float, and without it the
///    renderer blends in drawing order instead (WeightedOit::available);
///  - no glPolygonMode, wide lines, point sizes, glMapBuffer, double attributes, separate
///    blend functions per draw buffer, or GLSL beyond ES 3.00: no implicit int → float
///    conversions, every precision given by the ES prelude (highp float, int and samplers),
///    integer varyings flat;
///  - blending uses glBlendFuncSeparate with factors WebGL2 has; read-back is RGBA /
///    UNSIGNED_BYTE (Framebuffer::read).

#include <array>
#include <string>

namespace sw::render::glsl {

/// The shading language a source is compiled as.
enum class Dialect {
  kGlsl330,  ///< desktop OpenGL 3.3 core
  kEssl300,  ///< OpenGL ES 3.0 and WebGL2
};

/// The prelude of each dialect: the #version line and, for GLSL ES, the precisions.
inline constexpr const char* kPrelude330 = "#version 330 core\n";
inline constexpr const char* kPreludeEs300 =
    "#version 300 es\n"
    "precision highp float;\n"
    "precision highp int;\n"
    "precision highp sampler2D;\n"
    "precision highp isampler2D;\n";

/// The view transform and the data fetches shared by the mesh and line vertex shaders.
inline constexpr const char* kView = R"(
uniform mat4 uRot[4];   // column blocks j of the first four frame rows: v += uRot[j]*(a_j - uOrig[j])
uniform vec4 uOrig[4];  // interest point P (minus the mesh centre), in blocks of four
uniform int uBlocks;    // ceil(N/4), 1..4: texels per point of uPoints
uniform int uPersp;     // 1: perspective from the 4D eye at w = -uEye4; 0: orthographic
uniform float uEye4;
uniform mat4 uView;     // projection volume -> eye
uniform mat4 uProj;     // eye -> clip
uniform sampler2D uPoints;  // the points (minus the mesh centre), uBlocks vec4 texels each
// Texel i of a data texture, filled row by row.
vec4 texel(sampler2D t, int i) {
  int w = textureSize(t, 0).x;
  return texelFetch(t, ivec2(i % w, i / w), 0);
}
ivec4 itexel(isampler2D t, int i) {
  int w = textureSize(t, 0).x;
  return texelFetch(t, ivec2(i % w, i / w), 0);
}
// v = R (V - P) of point p, the first four rows of the frame.
vec4 to_view4(int p) {
  int i = p * uBlocks;
  vec4 v = uRot[0] * (texel(uPoints, i) - uOrig[0]);
  if (uBlocks > 1) v += uRot[1] * (texel(uPoints, i + 1) - uOrig[1]);
  if (uBlocks > 2) v += uRot[2] * (texel(uPoints, i + 2) - uOrig[2]);
  if (uBlocks > 3) v += uRot[3] * (texel(uPoints, i + 3) - uOrig[3]);
  return v;
}
// R t of a direction stored as uBlocks texels from texel i of t.
vec4 rot4(sampler2D t, int i) {
  vec4 v = uRot[0] * texel(t, i);
  if (uBlocks > 1) v += uRot[1] * texel(t, i + 1);
  if (uBlocks > 2) v += uRot[2] * texel(t, i + 2);
  if (uBlocks > 3) v += uRot[3] * texel(t, i + 3);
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
vec4 to_eye(vec4 v) { return uView * vec4(project3(v), 1.0); }
)";

// Colour maps of the 4D depth (colormap.hpp, ColorMap; the CPU copy is depth_colormap()):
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

// Triangles: corner gl_VertexID % 3 of triangle uFirst + gl_VertexID / 3, whose record is
// (vertex 0, vertex 1, vertex 2, simplex); or, drawn through the element array, the vertex
// gl_VertexID itself, shaded once for the triangles that share it within the draw's window. Smooth
// shading: per-corner normals made consistent with their triangle. A tangent plane's normal has no
// sign (one-sided surfaces, N-D tangent planes from eigenvectors), so each corner's normal is
// turned to the side of the triangle's own normal before interpolation; otherwise corners of
// opposite sign interpolate through zero and draw dark seams.
inline constexpr const char* kMeshVS = R"(
uniform isampler2D uTris;       // triangle records
uniform int uFirst;             // first record drawn
uniform int uIndexed;           // 1: an indexed draw, gl_VertexID is the vertex (no record read)
uniform sampler2D uTangents;    // per vertex: the tangent plane's U then V, uBlocks texels each
uniform sampler2D uVertexColors;
uniform sampler2D uSimplexColors;
uniform int uSmooth;
uniform int uVertexColor;
uniform int uSimplexColor;
// > 0: 4D visibility where 3D depths tie. The window depth is that of the point pushed back
// along its eye ray by uTieW times its place in the depth range (0 near, 1 far), so of two
// sheets the 3D projection lays on each other the one nearer the 4D eye is in front.
uniform float uTieW;
uniform vec2 uDepthRange;
uniform int uFlat;  // 1: the silhouette pass, every corner at one window depth
out vec3 vEye;
out vec3 vNormal;
out vec4 vColor;
flat out vec4 vSimplexColor;
out float vDepth;
out float vDist;
void main() {
  int p = gl_VertexID;
  ivec4 tri = ivec4(0);
  if (uIndexed == 0) {
    tri = itexel(uTris, uFirst + gl_VertexID / 3);
    int corner = gl_VertexID % 3;
    p = corner == 0 ? tri.x : corner == 1 ? tri.y : tri.z;
  }
  vec4 v = to_view4(p);
  vec4 e = to_eye(v);
  vEye = e.xyz;
  gl_Position = uProj * e;
  if (uTieW > 0.0) {
    float t = clamp((v.w - uDepthRange.x) / max(uDepthRange.y - uDepthRange.x, 1e-20), 0.0, 1.0);
    float d = length(e.xyz);
    vec4 back = uProj * vec4(e.xyz * ((d + uTieW * t) / max(d, 1e-20)), 1.0);
    gl_Position.z = back.z / back.w * gl_Position.w;
  }
  // One depth for all, exact through interpolation and clipping: with the depth test LESS the first fragment of a pixel passes, the rest
  // fail, so overlapping sheets tint it once.
  if (uFlat == 1) gl_Position.z = 0.0;
  vDepth = v.w;
  vDist = length(v);
  vColor = uVertexColor == 1 ? texel(uVertexColors, p) : vec4(1.0);
  vSimplexColor = uSimplexColor == 1 ? texel(uSimplexColors, tri.w) : vec4(1.0);
  vNormal = vec3(0.0, 0.0, 1.0);
  if (uSmooth == 1) {
    int t = p * 2 * uBlocks;
    vec3 a = mat3(uView) * dproject3(v, rot4(uTangents, t));
    vec3 b = mat3(uView) * dproject3(v, rot4(uTangents, t + uBlocks));
    vec3 n = cross(a, b);
    vec3 e0 = to_eye(to_view4(tri.x)).xyz, e1 = to_eye(to_view4(tri.y)).xyz,
         e2 = to_eye(to_view4(tri.z)).xyz;
    vNormal = dot(n, cross(e1 - e0, e2 - e0)) < 0.0 ? -n : n;
  }
}
)";

inline constexpr const char* kMeshFS = R"(
in vec3 vEye;
in vec3 vNormal;
in vec4 vColor;
flat in vec4 vSimplexColor;
in float vDepth;
in float vDist;
uniform int uSmooth;
uniform int uDepthColor;
uniform int uVertexColor;
uniform int uSimplexColor;
uniform vec4 uColor;
uniform float uOpacity;
uniform float uFade;       // > 0: fade out beyond this view distance (3-manifolds near the walker)
uniform vec2 uDepthRange;  // w of blue, w of red
uniform int uOit;          // weighted blended order-independent transparency pass
uniform float uOitDepth;   // eye distance of the object's centre (the weight's depth unit)
uniform int uFlat;         // 1: the silhouette pass, one unshaded colour
layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oWeight;
void main() {
  if (uFlat == 1) {
    oColor = vec4(uColor.rgb, uColor.a * uOpacity);
    oWeight = vec4(0.0);
    return;
  }
  vec3 n = cross(dFdx(vEye), dFdy(vEye));
  if (uSmooth == 1 && dot(vNormal, vNormal) > 1e-30) n = vNormal;
  n = dot(n, n) > 1e-30 ? normalize(n) : vec3(0.0, 0.0, 1.0);
  vec4 base = uColor;
  if (uVertexColor == 1) base = vColor;
  if (uSimplexColor == 1) base = vSimplexColor;
  if (uDepthColor == 1)
    base.rgb = depth_colormap((vDepth - uDepthRange.x) / max(uDepthRange.y - uDepthRange.x, 1e-20));
  vec3 to_eye = normalize(-vEye);
  float diff = abs(dot(n, to_eye));  // two-sided headlight: one-sided surfaces have no back
  float spec = pow(diff, 48.0) * 0.22;
  float a = base.a * uOpacity;
  if (uFade > 0.0) a *= 1.0 - smoothstep(0.55 * uFade, uFade, vDist);
  if (a < 0.003) discard;
  vec3 rgb = base.rgb * (0.30 + 0.70 * diff) + vec3(spec);
  if (uOit == 1) {
    // McGuire & Bavoil 2013: premultiplied colour and coverage summed with a weight that
    // falls off with depth; the revealage (product of 1 - a) goes into the alpha channel.
    float z = length(vEye) / max(uOitDepth, 1e-20);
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
inline constexpr const char* kOitVS = R"(
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

inline constexpr const char* kOitFS = R"(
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

// Lines as screen-aligned quads of a fixed pixel width (core profiles and WebGL2 have no wide
// lines): corner gl_VertexID % 6 of segment uFirst + gl_VertexID / 6, whose record is its two
// points (the quad's triangles are corners 0 1 2 and 2 1 3 of p0 − n, p0 + n, p1 − n, p1 + n,
// overlapping the neighbours by half a width at the joints). The `across` coordinate lets the
// fragment shader shade them as tubes.
inline constexpr const char* kLineVS = R"(
uniform isampler2D uSegs;       // segment records (point a, point b)
uniform int uFirst;             // first record drawn
uniform sampler2D uPointColors;  // one colour per point
uniform int uVertexColor;
uniform vec2 uViewportSize;
uniform float uWidth;
uniform float uLift;  // toward the 3D eye by this much (tubes ride above their surface); < 0: away
out vec4 fColor;
out float fAcross;
out float fDepth;
vec4 to_clip(vec4 v) {
  vec4 e = to_eye(v);
  float d = length(e.xyz);
  if (uLift != 0.0 && d > 1e-20) e.xyz *= max(d - uLift, 0.5 * d) / d;
  return uProj * e;
}
void main() {
  ivec4 seg = itexel(uSegs, uFirst + gl_VertexID / 6);
  int k = gl_VertexID % 6;
  int corner = k < 3 ? k : (k == 3 ? 2 : (k == 4 ? 1 : 3));
  bool second = corner >= 2;
  float side = corner == 1 || corner == 3 ? 1.0 : -1.0;
  vec4 v0 = to_view4(seg.x), v1 = to_view4(seg.y);
  vec4 p0 = to_clip(v0), p1 = to_clip(v1);
  int point = second ? seg.y : seg.x;
  fColor = uVertexColor == 1 ? texel(uPointColors, point) : vec4(1.0);
  fAcross = side;
  fDepth = second ? v1.w : v0.w;
  if (p0.w <= 0.0 || p1.w <= 0.0) {  // behind the camera: no quad
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);
    return;
  }
  vec2 s0 = p0.xy / p0.w * 0.5 * uViewportSize, s1 = p1.xy / p1.w * 0.5 * uViewportSize;
  vec2 d = s1 - s0;
  d = dot(d, d) > 1e-12 ? normalize(d) : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x) * (0.5 * uWidth);
  vec2 e = d * (0.5 * uWidth);  // overlap at joints
  vec4 p = second ? p1 : p0;
  vec2 off = side * n + (second ? e : -e);
  gl_Position = vec4(p.xy + off * p.w / (0.5 * uViewportSize), p.z, p.w);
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
    if (abs(fAcross) > 0.8) c.rgb *= 0.45;  // a darker rim outlines the tube
  }
  oColor = vec4(c.rgb, c.a * uAlpha);
}
)";

inline constexpr const char* kOverlayVS = R"(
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

inline constexpr const char* kOverlayFS = R"(
in vec4 vColor;
in vec2 vUv;
uniform sampler2D uGlyphs;
out vec4 oColor;
void main() {
  float cover = vUv.x < 0.0 ? 1.0 : texture(uGlyphs, vUv).r;
  oColor = vec4(vColor.rgb, vColor.a * cover);
}
)";

/// The stages of one program: the pieces of each source, in order (null: no more).
struct ProgramSource {
  const char* name;
  std::array<const char*, 2> vertex, fragment;
};

/// Every program of the renderer.
inline constexpr ProgramSource kMeshProgram{"mesh", {kView, kMeshVS}, {kColormap, kMeshFS}};
inline constexpr ProgramSource kLineProgram{"lines", {kView, kLineVS}, {kColormap, kLineFS}};
inline constexpr ProgramSource kOverlayProgram{
    "overlay", {kOverlayVS, nullptr}, {kOverlayFS, nullptr}};
inline constexpr ProgramSource kOitProgram{
    "transparency composite", {kOitVS, nullptr}, {kOitFS, nullptr}};
inline constexpr std::array<const ProgramSource*, 4> kPrograms = {&kMeshProgram, &kLineProgram,
                                                                  &kOverlayProgram, &kOitProgram};

/// A stage's full source for dialect `d`: the prelude, then the pieces.
inline std::string stage_source(Dialect d, const std::array<const char*, 2>& pieces) {
  std::string s = d == Dialect::kEssl300 ? kPreludeEs300 : kPrelude330;
  for (const char* p : pieces)
    if (p) s += p;
  return s;
}

}  // namespace sw::render::glsl
