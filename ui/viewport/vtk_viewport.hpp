#pragma once
// A Qt6 QOpenGLWidget that hosts VTK rendering. Debian's VTK Qt module is built against Qt5 and
// must not be linked into a Qt6 process, so this bridges the two directly: a
// vtkGenericOpenGLRenderWindow draws with the widget's context and blits into the widget's
// framebuffer, and VTK renders only inside paintGL(). Everything else asks for a frame with
// update().

#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;

namespace glint::ui {

class VtkViewport : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewport(QWidget* parent = nullptr);
  ~VtkViewport() override;

  vtkGenericOpenGLRenderWindow* render_window() const;
  // OpenGL 3.2 core with depth and stencil, what VTK 9.1 needs; set as the application's default
  // before the first widget exists.
  static QSurfaceFormat surface_format();
  // Framebuffer pixels per logical pixel (HiDPI).
  double pixel_ratio() const { return devicePixelRatioF(); }
  double last_frame_ms() const { return last_frame_ms_; }

 Q_SIGNALS:
  // Inside paintGL(), just before VTK renders: the place for per-frame state.
  void about_to_render();
  void frame_rendered(double milliseconds);

 protected:
  void initializeGL() override;
  void resizeGL(int width, int height) override;
  void paintGL() override;

 private:
  void finalize();
  void sync_size();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  bool painting_ = false;
  bool initialised_ = false;
  double last_frame_ms_ = 0;
};

}  // namespace glint::ui
