// Glint toon shading, vertex stage declarations (appended to VTK's normal declarations).
// Model coordinates (vertexMC) are world coordinates less the renderer's render origin, which
// the actor's translation adds back; every position uniform (projector centres, a point light,
// a perspective eye) is given in that frame, and VTK's vertex shift/scale is off.
// The renderer prepends #define GLINT_METHOD_k (0 off, 1 projected texture, 2 halfway vector)
// for each layer slot k and GLINT_HALFWAY (any halfway-vector layer), so every variant passes
// and computes only what its layers use: on dense meshes llvmpipe's cost per triangle grows with
// every interpolated value.
out vec3 glintPositionMCVSOutput;
out vec3 glintNormalMCVSOutput;
#if GLINT_HALFWAY
in vec3 glintTensorDiagMC;  // tangent direction tensor d dᵀ: (xx, yy, zz)
in vec3 glintTensorOffMC;   // and (xy, xz, yz)
in vec3 glintTangentMC;     // a tangent whose sign is meaningful (UV tangents), or zero
out vec3 glintTensorDiagVSOutput;
out vec3 glintTensorOffVSOutput;
out vec3 glintTangentVSOutput;
#endif
// Per projected layer: (u, v, depth along look over the depth range, N·(−look)). All four are
// affine in the vertex's position and normal, so interpolating them equals evaluating
// projective_texcoord() and projector_covers() at the fragment (normalising the interpolated
// normal would not change the facing sign).
#if GLINT_METHOD_0 == 1
out vec4 glintProjected0VSOutput;
#endif
#if GLINT_METHOD_1 == 1
out vec4 glintProjected1VSOutput;
#endif
#if GLINT_METHOD_2 == 1
out vec4 glintProjected2VSOutput;
#endif
#if GLINT_METHOD_3 == 1
out vec4 glintProjected3VSOutput;
#endif

vec4 glint_projector_coordinates(int i, vec3 p, vec3 n) {
  vec3 d = p - glintProjCenter[i].xyz;
  return vec4(dot(d, glintProjRight[i].xyz) * glintProjRight[i].w + 0.5,
              dot(d, glintProjUp[i].xyz) * glintProjUp[i].w + 0.5,
              dot(d, glintProjLook[i].xyz) / glintProjCenter[i].w, -dot(n, glintProjLook[i].xyz));
}
