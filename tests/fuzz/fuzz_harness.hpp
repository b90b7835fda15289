#pragma once
// What every fuzz harness checks: a parser either returns a value that satisfies its invariants
// or throws glint::InputError (a clear message naming the file). Anything else — another
// exception, a failed invariant, a sanitizer report — stops the run with a message.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "glint/mesh/error.hpp"

namespace glint::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

inline void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

// Runs `parse` on the input; InputError is the expected way to refuse it.
template <typename Parse>
void refuse_clearly(Parse&& parse) {
  try {
    parse();
  } catch (const InputError& e) {
    require(!e.reason().empty(), "an InputError without a reason");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: %s\n", e.what());
    fail("an exception other than InputError escaped");
  }
}

}  // namespace glint::fuzz
