// glint-make-textures OUTDIR [SIZE]: writes every built-in highlight texture as OUTDIR/NAME.png
// (RGBA, white with the shape in alpha), plus OUTDIR/contact-sheet.png showing them all on a
// dark ground. The PNGs in resources/textures come from here (scripts/make-textures.sh).

#include <charconv>
#include <filesystem>
#include <iostream>
#include <string>

#include "glint/mesh/error.hpp"
#include "glint/render/highlight_textures.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: glint-make-textures OUTDIR [SIZE]\n";
    return 2;
  }
  int size = 256;
  if (argc == 3) {
    const std::string_view text(argv[2]);
    if (std::from_chars(text.data(), text.data() + text.size(), size).ec != std::errc() || size < 16
        || size > 4096) {
      std::cerr << "error: SIZE: expected a whole number between 16 and 4096\n";
      return 2;
    }
  }
  const std::filesystem::path out(argv[1]);
  try {
    std::filesystem::create_directories(out);
    const auto& names = glint::builtin_texture_names();
    constexpr int kCell = 128, kColumns = 6;
    const int rows = int((names.size() + kColumns - 1) / kColumns);
    glint::Image sheet = glint::make_image(kCell * kColumns, kCell * rows, 38, 40, 48, 255);
    for (std::size_t i = 0; i < names.size(); ++i) {
      glint::write_png(glint::make_builtin_texture(names[i], size), out / (names[i] + ".png"));
      const glint::Image cell = glint::make_builtin_texture(names[i], kCell);
      const int ox = int(i % kColumns) * kCell, oy = int(i / kColumns) * kCell;
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x) {
          const float a = float(cell.pixel(x, y)[3]) / 255.f;
          std::uint8_t* p = sheet.pixel(ox + x, oy + y);
          for (int c = 0; c < 3; ++c)
            p[c] = static_cast<std::uint8_t>(float(p[c]) * (1 - a) + 255.f * a);
        }
    }
    glint::write_png(sheet, out / "contact-sheet.png");
  } catch (const glint::InputError& e) {
    std::cerr << "error: " << e.file() << ": " << e.detail() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
