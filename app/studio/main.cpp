// glint-studio: the authoring application. See docs/studio.md.

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>

#include "glint/render/display.hpp"
#include "glint/render/highlight_textures.hpp"

#include "compare/compare_view.hpp"
#include "main_window.hpp"
#include "panels/texture_library_panel.hpp"
#include "theme.hpp"
#include "viewport/vtk_viewport.hpp"

namespace {

QIcon app_icon() {
  const glint::Image star = glint::make_builtin_texture("sparkle", 128);
  QImage image(128, 128, QImage::Format_ARGB32_Premultiplied);
  image.fill(QColor(40, 36, 48));
  QPainter painter(&image);
  painter.drawImage(QRect(0, 0, 128, 128), glint::ui::to_qimage(star));
  return QIcon(QPixmap::fromImage(image));
}

}  // namespace

int main(int argc, char** argv) {
  QElapsedTimer since_start;
  since_start.start();
  // Debian's VTK renders through GLX: on Wayland sessions use XWayland.
  if (qEnvironmentVariableIsSet("WAYLAND_DISPLAY") && !qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "xcb");
  bool help = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    help = help || a == "--help" || a == "-h" || a == "--help-all" || a == "--version" || a == "-v";
  }
  // Help needs no window system.
  if (help) qputenv("QT_QPA_PLATFORM", "offscreen");
  if (!help && qgetenv("QT_QPA_PLATFORM") != "offscreen") {
    try {
      glint::require_display("glint-studio");
    } catch (const glint::DisplayUnavailable& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }
  }
  QSurfaceFormat::setDefaultFormat(glint::ui::VtkViewport::surface_format());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setApplicationName("Glint Studio");
  QApplication::setOrganizationName("Glint");
  QApplication::setApplicationVersion(GLINT_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Glint Studio: author stylized highlights on toon-shaded characters.\n"
      "Without MESH it opens the demo character with one highlight placed.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      "MESH",
      "A mesh (OBJ, OFF, PLY, STL), a character (glTF, GLB, FBX, DAE, B3D), a numbered mesh "
      "sequence (walk_0001.obj) or a highlight document (*.glint.json).");
  const QCommandLineOption sidecar({"s", "sidecar"},
                                   "Read and save the highlight document at FILE.", "FILE");
  const QCommandLineOption screenshot(
      "screenshot", "Render the window once, write it to FILE.png and exit.", "FILE.png");
  const QCommandLineOption size("size", "Window size for --screenshot (default 1440x900).", "WxH");
  const QCommandLineOption compare("compare", "Start in the side-by-side compare view.");
  const QCommandLineOption painter("painter", "Start with the texture painter in front.");
  const QCommandLineOption timings("timings", "Print the time from start to the first frame.");
  parser.addOptions({sidecar, screenshot, size, compare, painter, timings});
  parser.process(app);

  glint::ui::use_studio_theme(app);
  app.setWindowIcon(app_icon());
  glint::ui::MainWindow window;
  const bool unattended = parser.isSet(screenshot);
  int exit_code = 0;
  if (unattended) {
    window.set_error_sink([&](const QString& title, const QString& text) {
      std::fprintf(stderr, "error: %s: %s\n", qPrintable(title),
                   qPrintable(QString(text).replace("\n\n", ": ")));
      exit_code = 1;
    });
    QSize s(1440, 900);
    if (parser.isSet(size)) {
      const QStringList wh = parser.value(size).split('x');
      if (wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0)
        s = QSize(wh[0].toInt(), wh[1].toInt());
    }
    window.resize(s);
  }
  if (parser.isSet(compare)) window.set_compare(true);
  if (parser.isSet(painter)) window.show_painter();
  window.show();

  const QStringList files = parser.positionalArguments();
  std::optional<std::filesystem::path> sidecar_file;
  if (parser.isSet(sidecar))
    sidecar_file = std::filesystem::path(parser.value(sidecar).toStdString());
  // After a crash the autosaved work comes first (the artist may also say later).
  if (!unattended && window.offer_recovery()) {
  } else if (!files.isEmpty()) {
    window.open(std::filesystem::path(files.first().toStdString()), sidecar_file);
  } else {
    window.open_demo();
  }

  // The first frame with the character in it.
  bool reported = false;
  const auto first_frame = [&] {
    if (reported || !window.document().has_model()) return;
    reported = true;
    if (parser.isSet(timings))
      std::printf("first frame %.0f ms after start (mesh %.0f ms, curvature %.0f ms)\n",
                  double(since_start.nsecsElapsed()) / 1e6, window.document().model().load_ms,
                  window.document().model().curvature_ms);
    std::fflush(stdout);
  };
  QObject::connect(window.viewport(), &glint::ui::VtkViewport::frame_rendered, &app, first_frame);
  QObject::connect(window.compare_view()->projected(), &glint::ui::VtkViewport::frame_rendered,
                   &app, first_frame);

  if (unattended) {
    const QString out = parser.value(screenshot);
    QObject::connect(&window, &glint::ui::MainWindow::document_ready, &app, [&] {
      if (!window.document().has_model()) {  // the file did not open: no picture of nothing
        app.exit(exit_code != 0 ? exit_code : 1);
        return;
      }
      // Let the panels lay out, the viewports render and the compare masks settle.
      QTimer::singleShot(900, &app, [&] {
        if (parser.isSet(compare)) window.compare_view()->measure();
        QApplication::processEvents();
        if (!window.grab().save(out)) {
          std::fprintf(stderr, "error: %s: cannot write the screenshot\n", qPrintable(out));
          exit_code = 1;
        }
        app.exit(exit_code);
      });
    });
  }
  return app.exec();
}
