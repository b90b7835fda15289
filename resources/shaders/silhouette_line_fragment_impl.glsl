  // Beyond either end of its segment, a fragment belongs to the line only within the half
  // width of that end: round caps, which overlap into round joins.
  {
    float past = glintCapGS.x < 0.0 ? -glintCapGS.x : max(glintCapGS.x - glintCapGS.z, 0.0);
    if (past * past + glintCapGS.y * glintCapGS.y > 1.0) discard;
  }
