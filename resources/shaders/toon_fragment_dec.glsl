// Glint toon shading, fragment stage declarations (after all of VTK's declarations).
// Every function mirrors a CPU definition in the core (core/mesh, core/highlights), the reference:
//   halfway vector        halfway.hpp      halfway_vector()
//   tangent frame         anjyo.hpp        tangent_frame_from_tensor()
//   Anjyo operators       anjyo.hpp        anjyo_halfway(), anjyo_coverage()
//   projector             projector.hpp    projective_texcoord(), projector_covers()
//   toon ramp             toon_ramp.hpp    ramp_color(), shadow_band_end()
// Uniforms are declared by VTK from the custom uniforms the renderer sets.
in vec3 glintPositionMCVSOutput;
in vec3 glintNormalMCVSOutput;
#if GLINT_HALFWAY
in vec3 glintTensorDiagVSOutput;
in vec3 glintTensorOffVSOutput;
in vec3 glintTangentVSOutput;
#endif
#if GLINT_METHOD_0 == 1
in vec4 glintProjected0VSOutput;
#endif
#if GLINT_METHOD_1 == 1
in vec4 glintProjected1VSOutput;
#endif
#if GLINT_METHOD_2 == 1
in vec4 glintProjected2VSOutput;
#endif
#if GLINT_METHOD_3 == 1
in vec4 glintProjected3VSOutput;
#endif

vec3 glint_safe_normalize(vec3 v, vec3 fallback) {
  float l = length(v);
  return l > 1e-12 ? v / l : fallback;
}

// sgn(0) = +1, as the split operator (eq. 4) defines it (anjyo.cpp's sign()).
float glint_sign(float x) { return x < 0.0 ? -1.0 : 1.0; }

// glintLight / glintViewer: xyz and w = 0 for a direction (towards light or viewer), 1 for a position.
vec3 glint_halfway(vec3 p) {
  vec3 l = glintLight.w > 0.5 ? normalize(glintLight.xyz - p) : glintLight.xyz;
  vec3 v = glintViewer.w > 0.5 ? normalize(glintViewer.xyz - p) : glintViewer.xyz;
  vec3 s = l + v;
  float len = length(s);
  return len > 1e-6 ? s / len : vec3(0.0);
}

// The dominant direction of the tangent tensor plus glintTangentFallback times the reference's
// own tensor, in the plane orthogonal to n, signed to agree with `reference`
// (tangent_frame_from_tensor() on the CPU).
vec3 glint_tangent_direction(vec3 diag, vec3 off, vec3 n, vec3 reference) {
  vec3 r = reference - dot(reference, n) * n;
  float sgn = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (sgn + n.z);
  float b = n.x * n.y * a;
  vec3 t1 = vec3(1.0 + sgn * n.x * n.x * a, sgn * b, -sgn * n.x);
  vec3 t2 = vec3(b, sgn + n.y * n.y * a, -n.y);
  mat3 T = mat3(diag.x, off.x, off.y, off.x, diag.y, off.z, off.y, off.z, diag.z)
           + glintTangentFallback * outerProduct(r, r);
  float qa = dot(t1, T * t1), qb = dot(t1, T * t2), qc = dot(t2, T * t2);
  float phi = (abs(qb) + abs(qa - qc) > 0.0) ? 0.5 * atan(2.0 * qb, qa - qc) : 0.0;
  vec3 d = cos(phi) * t1 + sin(phi) * t2;
  return dot(d, reference) < 0.0 ? -d : d;
}

// a = (translate_u, translate_v, rotation, square_sigma), b = (scale_u, scale_v, split_u, split_v)
vec3 glint_anjyo(vec3 h, vec3 n, vec3 du, vec3 dv, vec4 a, vec4 b, float square_n) {
  h = glint_safe_normalize(h + a.x * du + a.y * dv, n);
  float c = cos(a.z), s = sin(a.z);
  vec3 ru = c * du + s * dv;
  vec3 rv = -s * du + c * dv;
  du = ru;
  dv = rv;
  h = glint_safe_normalize(h - b.x * dot(h, du) * du - b.y * dot(h, dv) * dv, n);
  h = glint_safe_normalize(h - b.z * glint_sign(dot(h, du)) * du - b.w * glint_sign(dot(h, dv)) * dv, n);
  if (a.w != 0.0) {
    float hu = dot(h, du), hv = dot(h, dv);
    float t = length(vec2(hu, hv));
    if (t > 1e-12) {
      float theta = min(acos(min(1.0, abs(hu) / t)), acos(min(1.0, abs(hv) / t)));
      float w = pow(sin(2.0 * theta), max(1.0, square_n));
      h = glint_safe_normalize(h - a.w * w * (hu * du + hv * dv), n);
    }
  }
  return h;
}

float glint_coverage(float x, float threshold, float softness) {
  if (softness <= 0.0) return x > threshold ? 1.0 : 0.0;
  float t = clamp((x - (threshold - softness)) / (2.0 * softness), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// `mode` is a compile-time constant per layer slot (GLINT_BLEND_k), so only one line survives.
vec3 glint_blend(vec3 base, vec3 color, float alpha, int mode) {
  if (mode == 1) return base + color * alpha;                      // add
  if (mode == 2) return vec3(1.0) - (vec3(1.0) - base) * (vec3(1.0) - color * alpha);  // screen
  return mix(base, color, alpha);                                   // normal
}

// A projected-texture layer over `color`: the texture where the projector covers the surface
// (projector_covers(): inside the [0,1]² footprint, facing it, within the depth range). The
// footprint test is arithmetic, not a clamp-to-border sampler, which costs llvmpipe twice as
// much per lookup; and there are no branches, since llvmpipe pays for both sides anyway.
// `lit`: 1 where N·L is above the ramp's shadow band (shadow_band_end()), else 0.
void glint_projected_layer(int i, int blend, sampler2D highlight, vec4 q, float lit, inout vec3 color, inout float covered) {
  vec4 texel = textureLod(highlight, q.xy, 0.0);  // no mipmaps: level 0, no derivatives
  vec2 from_centre = abs(q.xy - 0.5);
  float inside = float(max(from_centre.x, from_centre.y) <= 0.5 && q.w > 0.0 && abs(q.z) <= 1.0);
  float alpha = texel.a * inside * lit;
  covered = max(covered, alpha);
  color = glint_blend(color, glintLayerColor[i].rgb * texel.rgb, alpha * glintLayerColor[i].a, blend);
}

// A halfway-vector layer over `color` (Anjyo & Hiramitsu); `inside`: 1 on the layer's region.
void glint_halfway_layer(int i, int blend, vec3 n, vec3 h, vec3 du, vec3 dv, float inside, inout vec3 color, inout float covered) {
  vec3 edited = glint_anjyo(h, n, du, dv, glintAnjyoA[i], glintAnjyoB[i], glintAnjyoC[i].x);
  float alpha = glint_coverage(dot(n, edited), glintAnjyoC[i].y, glintAnjyoC[i].z) * inside;
  covered = max(covered, alpha);
  color = glint_blend(color, glintLayerColor[i].rgb, alpha * glintLayerColor[i].a, blend);
}
