// Draws one frame of a Glint projected highlight from its baked track (`glint keys export`):
// the layer's center, right, up, look, size and depth_range on that frame, in model coordinates.
// Call it per fragment with the model-space position and normal; it returns the highlight's
// texture coordinate in xy and, in z, 1 where the projector covers the point, else 0. Sample the
// layer's texture at xy (its bottom row at v = 0, clamped), and composite
//   alpha = texel.a * covered * intensity,  colour = layer colour * texel.rgb
// over your toon colour with the layer's blend mode, on the lit side of your ramp (Glint draws
// highlights only there). The same projection as Glint's projective_texcoord() and
// projector_covers() (core/highlights/include/glint/highlights/projector.hpp).
vec3 glint_projected_highlight(vec3 p, vec3 n, vec3 center, vec3 right, vec3 up, vec3 look,
                               vec2 size, float depth_range) {
  vec3 d = p - center;
  vec2 uv = vec2(dot(d, right) / size.x, dot(d, up) / size.y) + 0.5;
  vec2 from_centre = abs(uv - 0.5);
  bool covered = max(from_centre.x, from_centre.y) <= 0.5 && dot(n, -look) > 0.0
                 && abs(dot(d, look)) <= depth_range;
  return vec3(uv, covered ? 1.0 : 0.0);
}
