// Glint silhouette lines, fragment declarations: the capsule coordinates of
// silhouette_line_geometry, in units of the line's half width.
noperspective in vec3 glintCapGS;
