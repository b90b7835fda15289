#include "viewport/vtk_viewport.hpp"

#include <QElapsedTimer>
#include <QOpenGLContext>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkRendererCollection.h>

namespace glint::ui {

QSurfaceFormat VtkViewport::surface_format() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);
  // Not forward-compatible: VTK draws lines wider than one pixel with glLineWidth when the
  // driver allows it, which a forward-compatible context refuses.
  format.setOption(QSurfaceFormat::DeprecatedFunctions);
  return format;
}

VtkViewport::VtkViewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFormat(surface_format());
  window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  window_->SetMultiSamples(0);
  window_->SetFrameBlitModeToBlitToCurrent();  // into the widget's framebuffer, bound by Qt
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);

  // VTK asks to make its context current: activate the widget's context only. (QOpenGLWidget's
  // own makeCurrent() would also rebind its framebuffer under VTK's feet.)
  vtkNew<vtkCallbackCommand> make_current;
  make_current->SetClientData(this);
  make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* viewport = static_cast<VtkViewport*>(self);
    if (QOpenGLContext* c = viewport->context()) c->makeCurrent(c->surface());
  });
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);
  vtkNew<vtkCallbackCommand> is_current;
  is_current->SetClientData(this);
  is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* call_data) {
    auto* viewport = static_cast<VtkViewport*>(self);
    *static_cast<bool*>(call_data) =
        viewport->context() && QOpenGLContext::currentContext() == viewport->context();
  });
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);
  // A render requested outside paintGL() becomes a frame request.
  vtkNew<vtkCallbackCommand> frame;
  frame->SetClientData(this);
  frame->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* viewport = static_cast<VtkViewport*>(self);
    if (!viewport->painting_) viewport->update();
  });
  window_->AddObserver(vtkCommand::WindowFrameEvent, frame);
}

VtkViewport::~VtkViewport() {
  // QOpenGLWidget's destructor destroys the context after this object has stopped being a
  // VtkViewport: the handler below must not run then (it would call finalize() on it).
  if (context()) disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, nullptr);
  if (initialised_ && context()) {
    makeCurrent();
    finalize();
    doneCurrent();
  }
}

vtkGenericOpenGLRenderWindow* VtkViewport::render_window() const {
  return window_;
}

void VtkViewport::initializeGL() {
  window_->SetOwnContext(false);
  window_->SetReadyForRendering(true);
  window_->OpenGLInitContext();
  initialised_ = true;
  // The context goes away when the widget is re-parented (docking, floating): let VTK release
  // its resources while the context still exists; initializeGL() runs again afterwards.
  connect(
      context(), &QOpenGLContext::aboutToBeDestroyed, this,
      [this] {
        makeCurrent();
        finalize();
        doneCurrent();
      },
      Qt::DirectConnection);
}

void VtkViewport::finalize() {
  if (!initialised_) return;
  window_->Finalize();
  window_->SetReadyForRendering(false);
  initialised_ = false;
}

void VtkViewport::resizeGL(int, int) {
  sync_size();
}

void VtkViewport::sync_size() {
  // The framebuffer is the widget's size in device pixels (HiDPI), whatever resizeGL() was told.
  const double ratio = devicePixelRatioF();
  const int w = int(width() * ratio + 0.5), h = int(height() * ratio + 0.5);
  const int* now = window_->GetSize();
  if (now[0] != w || now[1] != h) window_->SetSize(w, h);
  window_->SetDPI(int(72 * ratio + 0.5));
}

void VtkViewport::paintGL() {
  if (!initialised_) return;
  painting_ = true;
  QElapsedTimer timer;
  timer.start();
  sync_size();
  Q_EMIT about_to_render();
  // Qt changes OpenGL state between frames behind VTK's cache of it.
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  window_->Render();
  state->Pop();
  painting_ = false;
  last_frame_ms_ = double(timer.nsecsElapsed()) / 1e6;
  Q_EMIT frame_rendered(last_frame_ms_);
}

}  // namespace glint::ui
