  // Glint toon shading (replaces VTK's lighting code).
  vec3 glintP = glintPositionMCVSOutput;
  vec3 glintN = normalize(glintNormalMCVSOutput);
  if (gl_FrontFacing == false) { glintN = -glintN; }
  vec3 glintL = glintLight.w > 0.5 ? normalize(glintLight.xyz - glintP) : glintLight.xyz;
  float glintDiffuse = max(dot(glintN, glintL), 0.0);
  float glintLit = float(dot(glintN, glintL) > glintShadowBandEnd);
  vec3 glintColor = glintBaseColor * texture(glintRamp, vec2(glintDiffuse, 0.5)).rgb;
  float glintCovered = 0.0;
#if GLINT_HALFWAY
  // The halfway vector and tangent frame matter only to halfway-vector layers.
  vec3 glintH = glint_halfway(glintP);
  vec3 glintReference = glintTangentMode == 1 ? glintTangentVSOutput : glintTangentReference;
  vec3 glintDu = glint_tangent_direction(glintTensorDiagVSOutput, glintTensorOffVSOutput, glintN, glintReference);
  vec3 glintDv = cross(glintN, glintDu);
#if GLINT_REGIONS
  // Each face's texel holds, per layer slot, whether the face is in that layer's region.
  ivec2 glintRegionSize = textureSize(glintRegionMask, 0);
  vec4 glintRegion = step(vec4(0.5), texelFetch(glintRegionMask,
      ivec2(gl_PrimitiveID % glintRegionSize.x, gl_PrimitiveID / glintRegionSize.x), 0));
#else
  vec4 glintRegion = vec4(1.0);
#endif
#endif
#if GLINT_METHOD_0 == 1
  glint_projected_layer(0, GLINT_BLEND_0, glintHighlight0, glintProjected0VSOutput, glintLit, glintColor, glintCovered);
#elif GLINT_METHOD_0 == 2
  glint_halfway_layer(0, GLINT_BLEND_0, glintN, glintH, glintDu, glintDv, glintRegion[0], glintColor, glintCovered);
#endif
#if GLINT_METHOD_1 == 1
  glint_projected_layer(1, GLINT_BLEND_1, glintHighlight1, glintProjected1VSOutput, glintLit, glintColor, glintCovered);
#elif GLINT_METHOD_1 == 2
  glint_halfway_layer(1, GLINT_BLEND_1, glintN, glintH, glintDu, glintDv, glintRegion[1], glintColor, glintCovered);
#endif
#if GLINT_METHOD_2 == 1
  glint_projected_layer(2, GLINT_BLEND_2, glintHighlight2, glintProjected2VSOutput, glintLit, glintColor, glintCovered);
#elif GLINT_METHOD_2 == 2
  glint_halfway_layer(2, GLINT_BLEND_2, glintN, glintH, glintDu, glintDv, glintRegion[2], glintColor, glintCovered);
#endif
#if GLINT_METHOD_3 == 1
  glint_projected_layer(3, GLINT_BLEND_3, glintHighlight3, glintProjected3VSOutput, glintLit, glintColor, glintCovered);
#elif GLINT_METHOD_3 == 2
  glint_halfway_layer(3, GLINT_BLEND_3, glintN, glintH, glintDu, glintDv, glintRegion[3], glintColor, glintCovered);
#endif
  if (glintMaskMode == 1) {
    glintColor = vec3(glintCovered > 0.5 ? 1.0 : 0.0);
  }
  gl_FragData[0] = vec4(glintColor, 1.0);
  // A silhouette line of width w lies half over the surface beside the rim. A curved surface
  // t pixels inside its rim stands in front of it by twice t of its depth slopes there (on a
  // sphere of radius R pixels: sqrt(2Rt) against a slope of sqrt(R/2t)), so stepping back by
  // w + 1 slopes keeps the line's inner half (t ≤ w/2) in front. Faces seen head-on (slope near
  // 0) do not move, so lines behind them stay hidden.
  gl_FragDepth = min(gl_FragCoord.z + glintLineReach * fwidth(gl_FragCoord.z), 1.0);
