#include "commands.hpp"

namespace glint::cli {

std::string usage(const std::string& command) {
  if (command == "info")
    return "usage: glint info MESH [--json]\n"
           "  Loads MESH (.obj .off .ply .stl, or a character: .gltf .glb .fbx .dae .b3d) and\n"
           "  reports counts, defects and size; for a character its parts, bones and clips.\n";
  if (command == "check")
    return "usage: glint check FILE... [--json]\n"
           "  Validates meshes and sidecars (with the model and textures a sidecar names)\n"
           "  without rendering. Exit status 0 when every file is usable, 1 when any is not.\n";
  if (command == "curvature")
    return "usage: glint curvature MESH [--radius R] [--signed] [--estimator smooth|eq11|eq12] "
           "[--out FILE.csv] "
           "[--json]\n"
           "  Principal curvatures per vertex (curvature tensor in a ball of radius R;\n"
           "  default 2 x mean edge length). --signed: convex > 0. --estimator: smooth ball\n"
           "  weights (default), eq11 hard ball, eq12 whole edge lengths (also --eq12).\n";
  if (command == "probe")
    return "usage: glint probe MESH --light X,Y,Z [--point-light] (--view X,Y,Z | --eye X,Y,Z\n"
           "                   [--target X,Y,Z]) [--sigma S] [--radius R] [--signed] [--exact]\n"
           "                   [--brute-force] [--json]\n"
           "  Maximal-intensity points and their highlight projectors. --light is the direction\n"
           "  towards the light (its position with --point-light); --view the direction towards\n"
           "  an orthographic viewer; --eye a perspective camera position.\n";
  if (command == "pose")
    return "usage: glint pose CHARACTER [--clip NAME|INDEX] (--frame N [--fps F] | --time "
           "SECONDS)\n"
           "                  --out POSED.ply|obj|off [--json]\n"
           "  Writes the character's flattened mesh posed at one time of a clip (world space):\n"
           "  node keys evaluated, vertices skinned. Frame 1 is the clip's start; --fps defaults\n"
           "  to 24. --clip defaults to the first clip; a file without clips gives its rest "
           "pose.\n";
  if (command == "render")
    return "usage: glint render MESH --light X,Y,Z [--point-light] (--view X,Y,Z | --eye X,Y,Z "
           "[--target X,Y,Z])\n"
           "                    [--method toon|projective|anjyo|compare] [--texture "
           "builtin:NAME|FILE.png]\n"
           "                    [--anjyo "
           "translate=a,b;rotate=deg;scale=du,dv;split=g1,g2;square=s,n]\n"
           "                    [--offset du,dv] [--rotate deg] [--scale su,sv] [--ramp "
           "builtin:NAME]\n"
           "                    [--silhouettes on|off] [--background '#rrggbb'] [--color "
           "'#rrggbb']\n"
           "                    [--size W,H] [--sigma S] [--radius R] --out FILE.png [--mask-out "
           "FILE.png] [--json]\n"
           "  Renders the toon-shaded character with stylised highlights to a PNG (needs an X "
           "display;\n"
           "  headless: xvfb-run -a glint render ...).\n"
           "       glint render --sidecar SIDECAR [--frames A-B | --frame N] --out "
           "DIR/frame_%04d.png\n"
           "                    [--size W,H] [--json]\n"
           "  Renders a highlight document's frames (keys evaluated, projectors tracked along the "
           "shot).\n";
  if (command == "keys")
    return "usage: glint keys export SIDECAR --format json|csv --out FILE [--frames A-B] [--json]\n"
           "       glint keys stability SIDECAR [--frames A-B] [--json]\n"
           "  export: the baked track: for every frame and layer the final projector (centre,\n"
           "  right, up, look, size), texture, colour, intensity and visibility, and for\n"
           "  halfway-vector layers the evaluated operator values.\n"
           "  stability: per layer, the largest frame-to-frame rotation (degrees) and translation\n"
           "  (projector sizes) outside jumps, and the frames where the maximum jumped or was "
           "lost.\n"
           "  --frames: a part of the document's range.\n";
  return "usage: glint COMMAND [OPTIONS]\n"
         "commands:\n"
         "  info        mesh counts, defects and size\n"
         "  check       validate meshes and sidecars without rendering\n"
         "  curvature   principal curvatures per vertex\n"
         "  probe       maximal-intensity points and highlight projectors\n"
         "  pose        a character's mesh posed at one time of a clip\n"
         "  render      toon rendering with stylised highlights, to PNG\n"
         "  keys        bake a highlight document's keys into a per-frame track; stability\n"
         "'glint COMMAND --help' describes one command; docs/cli.md has the details.\n";
}

}  // namespace glint::cli
