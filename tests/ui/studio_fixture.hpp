#pragma once
// Drives the real Studio window in tests: opens files synchronously, renders and grabs the
// viewport's framebuffer, finds the highlight's pixels, and sends mouse drags and wheel turns
// the way a user's hand would (press, several moves with the button held, release).

#include <filesystem>
#include <memory>
#include <optional>

#include <QImage>
#include <QPointF>

#include "main_window.hpp"

namespace glint::test {

// A highlight drawn in pure green so that its pixels can be told from the toon shading.
inline const glm::vec3 kMarkerColor{0.f, 1.f, 0.f};

struct Blob {
  std::size_t pixels = 0;
  QPointF centroid;
};

// The green pixels of a grabbed frame (logical pixels when the frame is device-sized).
Blob green_blob(const QImage& frame, double pixel_ratio = 1.0);
std::size_t changed_pixels(const QImage& a, const QImage& b, int tolerance = 24);

class StudioFixture {
 public:
  StudioFixture();
  ~StudioFixture();
  ui::MainWindow& window() { return *window_; }
  ui::StudioDocument& document() { return window_->document(); }
  ui::StudioViewport& viewport() { return *window_->viewport(); }

  // Opens and waits; false when the load failed (last_error() says why).
  bool open(const std::filesystem::path& file,
            const std::optional<std::filesystem::path>& sidecar = {});
  // Renders the main viewport and returns its framebuffer once the frame is complete (a
  // character's pose is computed on a thread: until it is ready the last frame stays on show).
  QImage grab();
  // The framebuffer of one render now, complete or not (`complete` says which).
  QImage grab_as_is(bool* complete = nullptr);
  // Makes layer `index` a green marker (undoable edit, then the undo history is cleared).
  void mark_layer(int index);

  std::optional<QString> error_title, error_text;

 private:
  std::unique_ptr<ui::MainWindow> window_;
};

void drag(QWidget* widget, QPointF from, QPointF to, Qt::MouseButton button = Qt::LeftButton,
          Qt::KeyboardModifiers modifiers = Qt::NoModifier, int steps = 12);
void wheel(QWidget* widget, QPointF at, int notches,
           Qt::KeyboardModifiers modifiers = Qt::NoModifier);
QPointF qt(const glm::vec2& p);

// Two unit spheres two apart along x: two connected components (0 at x < 0, 1 at x > 0).
std::filesystem::path write_two_spheres(const std::filesystem::path& dir);
// The same as a glTF character: node "Head" (mesh "HeadMesh", material "Skin") at x < 0 and
// node "Sword" (mesh "SwordMesh", material "Steel") at x > 0.
std::filesystem::path write_two_sphere_character(const std::filesystem::path& dir);
// Its animated cousin (leaping_sword_character): Head at x = −1.5, Sword at 1.5, and clip "Leap"
// (1 s) that moves the Sword to (−1.5, 4, 0) between 0.5 s and 0.5 s + 1/24.
std::filesystem::path write_leaping_character(const std::filesystem::path& dir);

}  // namespace glint::test
