#include "studio_fixture.hpp"

#include <fstream>

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>

#include "glint/io/mesh_io.hpp"

#include "gltf_writer.hpp"
#include "shapes.hpp"

namespace glint::test {

Blob green_blob(const QImage& frame, double pixel_ratio) {
  Blob b;
  double sx = 0, sy = 0;
  const QImage image = frame.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      const QRgb c = row[x];
      if (qGreen(c) > 150 && qRed(c) < 110 && qBlue(c) < 110) {
        ++b.pixels;
        sx += x + 0.5;
        sy += y + 0.5;
      }
    }
  }
  if (b.pixels) b.centroid = QPointF(sx / double(b.pixels), sy / double(b.pixels)) / pixel_ratio;
  b.pixels = std::size_t(double(b.pixels) / (pixel_ratio * pixel_ratio));
  return b;
}

std::size_t changed_pixels(const QImage& a, const QImage& b, int tolerance) {
  if (a.size() != b.size()) return std::size_t(a.width()) * std::size_t(a.height());
  const QImage x = a.convertToFormat(QImage::Format_RGB32),
               y = b.convertToFormat(QImage::Format_RGB32);
  std::size_t n = 0;
  for (int row = 0; row < x.height(); ++row) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    for (int col = 0; col < x.width(); ++col)
      if (std::abs(qRed(p[col]) - qRed(q[col])) > tolerance
          || std::abs(qGreen(p[col]) - qGreen(q[col])) > tolerance
          || std::abs(qBlue(p[col]) - qBlue(q[col])) > tolerance)
        ++n;
  }
  return n;
}

StudioFixture::StudioFixture() : window_(std::make_unique<ui::MainWindow>()) {
  window_->set_error_sink([this](const QString& title, const QString& text) {
    error_title = title;
    error_text = text;
  });
  window_->resize(1440, 900);
  window_->show();
  if (!QTest::qWaitForWindowExposed(window_.get())) qWarning("the Studio window was not exposed");
}

StudioFixture::~StudioFixture() {
  // Tests never leave a modified document behind a question.
  window_->document().undo_stack()->setClean();
  window_->close();
}

bool StudioFixture::open(const std::filesystem::path& file,
                         const std::optional<std::filesystem::path>& sidecar) {
  error_title.reset();
  window_->open(file, sidecar);
  window_->loader().wait(120000);
  QApplication::processEvents();
  return !error_title.has_value();
}

QImage StudioFixture::grab_as_is(bool* complete) {
  QApplication::processEvents();  // pending layout: the frame is grabbed at the size shown
  QImage frame = viewport().grabFramebuffer();
  if (complete) *complete = !viewport().scene().stats().pending;  // of this frame, not a later one
  QApplication::processEvents();
  return frame;
}

QImage StudioFixture::grab() {
  QElapsedTimer clock;
  clock.start();
  bool complete = false;
  QImage frame = grab_as_is(&complete);
  while (!complete && clock.elapsed() < 60000) {
    QTest::qWait(2);
    frame = grab_as_is(&complete);
  }
  return frame;
}

void StudioFixture::mark_layer(int index) {
  document().edit_layer(index, "Mark", [](HighlightLayer& l) {
    l.color = kMarkerColor;
    l.intensity = 1.f;
    l.blend = BlendMode::Normal;
  });
  document().undo_stack()->clear();
}

namespace {

void send_mouse(QWidget* widget, QEvent::Type type, QPointF p, Qt::MouseButton button,
                Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
  QMouseEvent event(type, p, widget->mapToGlobal(p), button, buttons, modifiers);
  QApplication::sendEvent(widget, &event);
}

}  // namespace

void drag(QWidget* widget, QPointF from, QPointF to, Qt::MouseButton button,
          Qt::KeyboardModifiers modifiers, int steps) {
  send_mouse(widget, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton, modifiers);
  send_mouse(widget, QEvent::MouseButtonPress, from, button, button, modifiers);
  for (int i = 1; i <= steps; ++i) {
    const QPointF p = from + (to - from) * (double(i) / steps);
    send_mouse(widget, QEvent::MouseMove, p, Qt::NoButton, button, modifiers);
    QApplication::processEvents();
  }
  send_mouse(widget, QEvent::MouseButtonRelease, to, button, Qt::NoButton, modifiers);
  QApplication::processEvents();
}

void wheel(QWidget* widget, QPointF at, int notches, Qt::KeyboardModifiers modifiers) {
  QWheelEvent event(at, widget->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                    modifiers, Qt::NoScrollPhase, false);
  QApplication::sendEvent(widget, &event);
  QApplication::processEvents();
}

QPointF qt(const glm::vec2& p) {
  return {p.x, p.y};
}

std::filesystem::path write_two_spheres(const std::filesystem::path& dir) {
  TriangleMesh a = make_icosphere(4, 1.0);
  TriangleMesh both;
  for (int side = 0; side < 2; ++side) {
    const Index base = Index(both.positions.size());
    for (const glm::vec3& p : a.positions)
      both.positions.push_back(p + glm::vec3(side == 0 ? -1.5f : 1.5f, 0.f, 0.f));
    for (const glm::uvec3& t : a.triangles)
      both.triangles.push_back(t + glm::uvec3(base));
  }
  const std::filesystem::path file = dir / "two_spheres.off";
  save_mesh_off(both, file);
  return file;
}

std::filesystem::path write_two_sphere_character(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "knight.gltf";
  std::ofstream(file) << two_sphere_character(1.5, 4);
  return file;
}

std::filesystem::path write_leaping_character(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "leap.gltf";
  std::ofstream(file) << leaping_sword_character(4);
  return file;
}

}  // namespace glint::test
