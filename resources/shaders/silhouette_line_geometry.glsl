//VTK::System::Dec
// Glint silhouette lines: each segment becomes a capsule, the rectangle of the line's width
// lengthened by half the width at both ends, whose fragments beyond an end the fragment stage
// keeps only within half the width of it (silhouette_line_fragment_impl). Where segments meet,
// the caps overlap into a round join; where a chain ends, it ends round. One draw replaces wide
// lines plus a sphere per end, which cost llvmpipe a second pass over every end.
// The //VTK:: tags are VTK's, in the places its wide-line template has them: VTK fills them for
// this actor's features (clipping planes, picking, colours), indexing the input vertex by i.

//VTK::PositionVC::Dec
//VTK::PrimID::Dec
//VTK::Color::Dec
//VTK::Normal::Dec
//VTK::Light::Dec
//VTK::TCoord::Dec
//VTK::Picking::Dec
//VTK::DepthPeeling::Dec
//VTK::Clip::Dec
//VTK::Output::Dec

uniform vec2 glintViewportHalf;  // half the viewport, pixels
uniform float glintLineRadius;   // half the line width, pixels
// Along the segment from its first end, across it, and its length: in units of the radius.
noperspective out vec3 glintCapGS;

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

void main()
{
  vec4 clip0 = gl_in[0].gl_Position;
  vec4 clip1 = gl_in[1].gl_Position;
  // An end behind the eye has no place on screen (the camera sits inside the model).
  if (clip0.w <= 0.0 || clip1.w <= 0.0) return;
  vec2 pixel0 = clip0.xy / clip0.w * glintViewportHalf;
  vec2 pixel1 = clip1.xy / clip1.w * glintViewportHalf;
  float r = max(glintLineRadius, 0.5);
  float len = length(pixel1 - pixel0);
  // A segment seen end-on is a dot: its two caps.
  vec2 along = len > 1e-4 * r ? (pixel1 - pixel0) / len : vec2(1.0, 0.0);
  vec2 across = vec2(-along.y, along.x);
  for (int j = 0; j < 4; j++)
  {
    int i = j / 2;
    float side = (j % 2) == 0 ? -1.0 : 1.0;
    float end = i == 0 ? -1.0 : 1.0;

    //VTK::PrimID::Impl

    //VTK::Clip::Impl

    //VTK::Color::Impl

    //VTK::Normal::Impl

    //VTK::Light::Impl

    //VTK::TCoord::Impl

    //VTK::DepthPeeling::Impl

    //VTK::Picking::Impl

    // VC position of this fragment
    //VTK::PositionVC::Impl

    vec4 clip = gl_in[i].gl_Position;
    vec2 pixel = (i == 0 ? pixel0 : pixel1) + r * (end * along + side * across);
    glintCapGS = vec3(i == 0 ? -1.0 : len / r + 1.0, side, len / r);
    gl_Position = vec4(pixel / glintViewportHalf * clip.w, clip.z, clip.w);
    EmitVertex();
  }
  EndPrimitive();
}
