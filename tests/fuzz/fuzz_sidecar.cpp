// The sidecar reader: any bytes are refused with InputError or read into a document that is
// written back and read again to the same document and the same bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "glint/io/sidecar.hpp"

#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glint;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::refuse_clearly([&] {
    const HighlightDocument document = sidecar_from_json(text, "input.glint.json");
    const std::string written = sidecar_to_json(document);
    HighlightDocument again;
    try {
      again = sidecar_from_json(written, "written.glint.json");
    } catch (const InputError& e) {
      std::fprintf(stderr, "fuzz: %s\n", e.what());
      fuzz::fail("Glint cannot read back a sidecar it wrote");
    }
    fuzz::require(sidecar_to_json(again) == written, "save → load → save changed the bytes");
  });
  return 0;
}
