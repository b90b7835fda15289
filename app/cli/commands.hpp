#pragma once
// The `glint` subcommands. Each parses its own options, calls the core and prints its result;
// errors propagate as exceptions that main() turns into one "error: ..." line and an exit code.

#include <iosfwd>
#include <string>
#include <vector>

namespace glint::cli {

using Tokens = std::vector<std::string>;

int run_check(const Tokens& tokens, std::ostream& out);
int run_info(const Tokens& tokens, std::ostream& out);
int run_curvature(const Tokens& tokens, std::ostream& out);
int run_probe(const Tokens& tokens, std::ostream& out);
int run_pose(const Tokens& tokens, std::ostream& out);
#ifdef GLINT_WITH_RENDER
int run_render(const Tokens& tokens, std::ostream& out);
int run_render_shot(const Tokens& tokens, std::ostream& out);  // render --sidecar
int run_keys(const Tokens& tokens, std::ostream& out);
#endif

// Usage text of one subcommand, or of the whole tool for an empty name.
std::string usage(const std::string& command);

}  // namespace glint::cli
