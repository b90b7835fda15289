// glint: the headless command-line tool. Thin by design: parse, call the libraries, print.
// Every failure ends as one "error: <file or option>: <reason>" line on stderr and a non-zero
// exit status (1: bad input, 2: bad command line, 3: internal error, 4: no display to render
// on), never a signal.

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "glint/mesh/error.hpp"
#ifdef GLINT_WITH_RENDER
#include "glint/render/display.hpp"
#endif

#include "arguments.hpp"
#include "commands.hpp"

namespace {

int dispatch(const std::string& command, const glint::cli::Tokens& rest) {
  using namespace glint::cli;
  for (const std::string& t : rest)
    if (t == "--help" || t == "-h") {
      std::cout << usage(command);
      return 0;
    }
  if (command == "check") return run_check(rest, std::cout);
  if (command == "info") return run_info(rest, std::cout);
  if (command == "curvature") return run_curvature(rest, std::cout);
  if (command == "probe") return run_probe(rest, std::cout);
  if (command == "pose") return run_pose(rest, std::cout);
#ifdef GLINT_WITH_RENDER
  if (command == "render") return run_render(rest, std::cout);
  if (command == "keys") return run_keys(rest, std::cout);
#endif
  throw UsageError(command, "unknown command (try 'glint --help')");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << glint::cli::usage("");
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "glint " << GLINT_VERSION << '\n';
    return 0;
  }
  const std::string command = args[0];
  try {
    return dispatch(command, {args.begin() + 1, args.end()});
  } catch (const glint::InputError& e) {
    std::cerr << "error: " << e.file() << ": " << e.detail() << '\n';
    return 1;
  } catch (const glint::cli::UsageError& e) {
    std::cerr << "error: " << e.subject() << ": " << e.what() << '\n';
    return 2;
#ifdef GLINT_WITH_RENDER
  } catch (const glint::DisplayUnavailable& e) {
    std::cerr << "error: " << command << ": " << e.what() << '\n';
    return 4;
#endif
  } catch (const std::bad_alloc&) {
    std::cerr << "error: " << command << ": out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << command << ": " << e.what() << '\n';
    return 3;
  }
}
