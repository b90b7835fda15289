#include "main_window.hpp"

#include <algorithm>

#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QCursor>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include "glint/io/sidecar.hpp"
#include "glint/mesh/error.hpp"
#include "glint/render/image.hpp"

#include "compare/compare_view.hpp"
#include "painter/texture_painter.hpp"
#include "panels/layers_panel.hpp"
#include "panels/properties_panel.hpp"
#include "panels/scene_panel.hpp"
#include "panels/texture_library_panel.hpp"
#include "timeline/dope_sheet.hpp"
#include "timeline/key_context.hpp"
#include "timeline/timeline_panel.hpp"

namespace glint::ui {

namespace {

constexpr int kMaxRecent = 10;
// Where the demo's own copy of the character lives (never a recent file).
std::filesystem::path demo_folder() {
  std::error_code ec;
  return std::filesystem::temp_directory_path(ec) / "glint-demo";
}

bool is_sidecar_name(const QString& file) {
  return file.endsWith(".glint.json", Qt::CaseInsensitive);
}
bool is_model_name(const QString& file) {
  for (const std::string& ext : mesh_file_extensions())
    if (file.endsWith(QString::fromStdString(ext), Qt::CaseInsensitive)) return true;
  return false;
}

// A new model's document: one highlight, ready to drag.
HighlightDocument starter_document() {
  HighlightDocument d;
  HighlightLayer layer;
  layer.id = 1;
  layer.name = "Highlight 1";
  layer.texture = "builtin:star";
  d.layers.push_back(layer);
  return d;
}

}  // namespace

MainWindow::MainWindow() {
  setObjectName("GlintStudio");
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  resize(1440, 900);

  central_ = new QStackedWidget(this);
  viewport_ = new StudioViewport(document_, brush_, central_);
  compare_ = new CompareView(document_, brush_, viewport_->camera(), central_);
  document_.set_shown_maxima([this](int layer) -> std::optional<SurfacePoint> {
    const SolvedLayer* s = viewport_->scene().solved_layer(layer);
    if (!s || !s->found) return std::nullopt;
    return SurfacePoint{s->maximum.face, float(s->maximum.alpha), float(s->maximum.beta)};
  });
  central_->addWidget(viewport_);
  central_->addWidget(compare_);
  setCentralWidget(central_);

  fps_label_ = new QLabel(this);
  stage_label_ = new QLabel(this);
  stage_label_->setObjectName("stage");
  iou_label_ = new QLabel(this);
  problems_label_ = new QLabel(this);
  model_label_ = new QLabel(this);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->hide();
  statusBar()->addWidget(model_label_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  statusBar()->addPermanentWidget(problems_label_);
  problems_label_->hide();
  statusBar()->addPermanentWidget(iou_label_);
  statusBar()->addPermanentWidget(stage_label_);
  statusBar()->addPermanentWidget(fps_label_);
  iou_label_->hide();

  build_docks();
  build_actions();
  qApp->installEventFilter(this);
  autosave_ = std::make_unique<Autosave>(
      document_, [this] { return camera_state(viewport_->camera()); }, this);
  connect(autosave_.get(), &Autosave::failed, this, [this](const QString& m) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(m), 8000);
  });

  connect(&loader_, &MeshLoader::progress, this, [this](const QString& stage, double fraction) {
    progress_->show();
    cancel_->show();
    progress_->setValue(int(fraction * 1000));
    progress_->setFormat(stage + "  %p%");
    // Wide enough for the stage's whole text at 100 %, never clipped.
    const int needed = progress_->fontMetrics().horizontalAdvance(stage + "  100%") + 32;
    progress_->setMinimumWidth(std::max(progress_->minimumWidth(), needed));
  });
  connect(&loader_, &MeshLoader::loaded, this, &MainWindow::model_loaded);
  connect(&loader_, &MeshLoader::failed, this, &MainWindow::load_failed);
  connect(&loader_, &MeshLoader::cancelled, this, [this] {
    progress_->hide();
    cancel_->hide();
    restoring_.reset();
    statusBar()->showMessage(tr("Opening cancelled"), 4000);
  });
  connect(cancel_, &QToolButton::clicked, &loader_, &MeshLoader::cancel);
  connect(&document_, &StudioDocument::modified_changed, this, &MainWindow::update_title);
  connect(&document_, &StudioDocument::model_replaced, this, &MainWindow::update_title);
  connect(viewport_, &VtkViewport::frame_rendered, this, &MainWindow::update_stats);
  connect(compare_->projected(), &VtkViewport::frame_rendered, this, &MainWindow::update_stats);
  for (StudioViewport* v : {viewport_, compare_->projected(), compare_->halfway()})
    connect(v, &StudioViewport::status_message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 4000); });
  connect(compare_, &CompareView::coverage_measured, this, [this](double iou) {
    iou_label_->setText(tr("Coverage IoU %1").arg(iou, 0, 'f', 3));
    iou_label_->setToolTip(
        tr("Intersection over union of the projected-texture and halfway-vector masks"));
    iou_label_->show();
  });
  connect(scene_, &ScenePanel::silhouettes_changed, this, [this](const SilhouetteStyle& s) {
    for (StudioViewport* v : {viewport_, compare_->projected(), compare_->halfway()})
      v->scene().set_silhouettes(s);
  });
  connect(properties_, &PropertiesPanel::tool_requested, this, &MainWindow::set_tool);
  connect(properties_, &PropertiesPanel::paint_texture_requested, this, &MainWindow::show_painter);
  restore_settings();
  update_title();
}

MainWindow::~MainWindow() {
  loader_.cancel();
}

void MainWindow::build_docks() {
  const auto dock = [this](const QString& title, const QString& name, QWidget* content,
                           Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  layers_ = new LayersPanel(document_, this);
  properties_ = new PropertiesPanel(document_, this);
  scene_ = new ScenePanel(document_, this);
  library_ = new TextureLibraryPanel(document_, this);
  painter_ = new TexturePainter(document_, brush_, this);
  connect(viewport_, &StudioViewport::brush_changed, painter_,
          &TexturePainter::sync_brush_controls);
  QDockWidget* layers = dock(tr("Layers"), "LayersDock", layers_, Qt::LeftDockWidgetArea);
  QDockWidget* library = dock(tr("Textures"), "TexturesDock", library_, Qt::LeftDockWidgetArea);
  QDockWidget* properties =
      dock(tr("Properties"), "PropertiesDock", properties_, Qt::RightDockWidgetArea);
  QDockWidget* scene = dock(tr("Scene"), "SceneDock", scene_, Qt::RightDockWidgetArea);
  painter_dock_ = dock(tr("Texture Painter"), "PainterDock", painter_, Qt::RightDockWidgetArea);
  splitDockWidget(layers, library, Qt::Vertical);
  tabifyDockWidget(properties, scene);
  tabifyDockWidget(scene, painter_dock_);
  properties->raise();
  resizeDocks({layers, properties}, {260, 340}, Qt::Horizontal);
  resizeDocks({layers, library}, {260, 420}, Qt::Vertical);
  timeline_ = new TimelinePanel(document_, this);
  QDockWidget* timeline = dock(tr("Timeline"), "TimelineDock", timeline_, Qt::BottomDockWidgetArea);
  resizeDocks({timeline}, {170}, Qt::Vertical);
  connect(timeline_, &TimelinePanel::status_message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 4000); });
  connect(timeline_, &TimelinePanel::playback_rate, this, [this](double target, double shown) {
    fps_label_->setText(tr("playing %1 fps · shown %2 fps").arg(target).arg(shown, 0, 'f', 1));
  });
  // Playback counts the frames really shown: complete, and each frame once (a character's frame
  // still being posed redraws the one before).
  connect(viewport_, &VtkViewport::frame_rendered, this, [this] {
    if (viewport_->scene().stats().pending || document_.frame() == last_drawn_frame_) return;
    last_drawn_frame_ = document_.frame();
    timeline_->frame_drawn();
  });
  connect(&document_, &StudioDocument::frame_changed, this, &MainWindow::frame_changed);
}

bool MainWindow::offer_recovery() {
  const std::vector<RecoveryRecord> found = orphaned_recoveries(autosave_->folder());
  if (found.empty()) return false;
  const RecoveryRecord& r = found.front();
  if (error_sink_) return false;  // unattended: never block on a question
  QMessageBox box(QMessageBox::Warning, tr("Restore autosaved work?"),
                  tr("Glint Studio did not close properly. Unsaved work on %1 was autosaved %2.")
                      .arg(QString::fromStdString(r.sidecar.filename().string()),
                           QLocale().toString(r.saved.toLocalTime(), QLocale::ShortFormat)),
                  QMessageBox::NoButton, this);
  box.setInformativeText(
      tr("Restore opens it with the changes; Discard deletes the autosaved "
         "copy; Later keeps it for File ▸ Recover Autosaved Work."));
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box.addButton(tr("Later"), QMessageBox::RejectRole);
  box.setDefaultButton(restore);
  box.exec();
  if (box.clickedButton() == discard) {
    remove_recovery(r.folder);
    return false;
  }
  if (box.clickedButton() != restore) return false;
  return restore_recovery(r);
}

bool MainWindow::restore_recovery(const RecoveryRecord& record) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(record.model, ec)) {
    show_error(tr("Cannot restore autosaved work"),
               tr("%1\n\nThe model it was made on is gone; the autosaved copy is kept in %2.")
                   .arg(QString::fromStdString(record.model.string()),
                        QString::fromStdString(record.folder.string())));
    return false;
  }
  if (!confirm_discard()) return false;
  restoring_ = record;
  open(record.model, record.sidecar);
  return true;
}

void MainWindow::frame_changed() {
  // A keyed camera moves the view with the frame; otherwise the view stays the artist's.
  if (document_.highlights().camera_keys.empty()) return;
  apply_camera_state(viewport_->camera(), document_.shown().camera);
  viewport_->camera_moved();
}

std::vector<ChannelId> MainWindow::insert_key(QWidget* hovered) {
  std::vector<ChannelId> channels =
      channels_to_key(document_, hovered ? hovered : QApplication::widgetAt(QCursor::pos()),
                      QApplication::focusWidget(), central_);
  if (channels.empty()) return channels;
  document_.insert_keys(tr("Insert Key"), channels);
  statusBar()->showMessage(
      tr("Keyed %1 on frame %2")
          .arg(channels.size() == 1
                   ? QString::fromStdString(channel_label(document_.highlights(), channels[0]))
                   : tr("%n channel(s)", nullptr, int(channels.size())))
          .arg(document_.frame()),
      4000);
  return channels;
}

std::vector<ChannelId> MainWindow::delete_key(QWidget* hovered) {
  std::vector<ChannelId> channels =
      channels_to_key(document_, hovered ? hovered : QApplication::widgetAt(QCursor::pos()),
                      QApplication::focusWidget(), central_);
  if (!document_.remove_keys_on_frame(tr("Delete Key"), channels)) {
    statusBar()->showMessage(tr("No key on frame %1 to delete").arg(document_.frame()), 4000);
    return {};
  }
  statusBar()->showMessage(tr("Deleted keys on frame %1").arg(document_.frame()), 4000);
  return channels;
}

void MainWindow::build_actions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::open_dialog);
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("Open &Demo Character"), this, &MainWindow::open_demo);
  file->addSeparator();
  file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] {
    const QString start = QString::fromStdString(document_.sidecar_path().string());
    const QString f = QFileDialog::getSaveFileName(this, tr("Save Highlight Document"), start,
                                                   tr("Glint documents (*.glint.json)"));
    if (f.isEmpty()) return;
    save_as(std::filesystem::path((is_sidecar_name(f) ? f : f + ".glint.json").toStdString()));
  });
  file->addAction(tr("Recover Autosaved &Work…"), this, [this] {
    if (!offer_recovery())
      statusBar()->showMessage(tr("No autosaved work left by a Studio that closed unexpectedly"),
                               4000);
  });
  file->addSeparator();
  file->addAction(tr("&Import Texture…"), this, [this] { library_->import_dialog(); });
  file->addAction(tr("Save &Screenshot…"), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save Screenshot"), QString(),
                                                   tr("PNG images (*.png)"));
    if (!f.isEmpty() && !grab().save(f)) show_error(tr("Cannot save screenshot"), f);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_.undo_stack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcuts(QKeySequence::Undo);
  // Changes since the key are no undo step of their own: Undo drops them first.
  disconnect(undo, &QAction::triggered, nullptr, nullptr);
  connect(undo, &QAction::triggered, this, [this] {
    if (!document_.drop_changes_since_key()) document_.undo_stack()->undo();
  });
  undo_action_ = undo;
  QAction* redo = document_.undo_stack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts(
      {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  edit->addAction(tr("&Add Layer"), QKeySequence(Qt::SHIFT | Qt::Key_A), layers_,
                  &LayersPanel::add_layer);
  edit->addAction(tr("&Remove Layer"), QKeySequence(Qt::Key_Delete), layers_,
                  &LayersPanel::remove_layer);
  edit->addAction(tr("Move Layer &Up"), QKeySequence(Qt::CTRL | Qt::Key_BracketLeft), this,
                  [this] { layers_->move_layer(-1); });
  edit->addAction(tr("Move Layer &Down"), QKeySequence(Qt::CTRL | Qt::Key_BracketRight), this,
                  [this] { layers_->move_layer(1); });
  edit->addAction(tr("&Solo Layer"), QKeySequence(Qt::Key_S), layers_, &LayersPanel::toggle_solo);
  edit->addAction(tr("Reset &Projector"), QKeySequence(Qt::ALT | Qt::Key_R), this, [this] {
    document_.edit_layer(document_.current_layer(), tr("Reset Projector"),
                         [](HighlightLayer& l) { l.offsets = {}; });
  });

  QMenu* view = menuBar()->addMenu(tr("&View"));
  // F frames the model in the view shown: in the compare view, for one pane's shape.
  view->addAction(tr("&Frame All"), QKeySequence(Qt::Key_F), this, [this] {
    (central_->currentIndex() == 1 ? compare_->projected() : viewport_)->frame_all();
  });
  QMenu* views = view->addMenu(tr("Standard &Views"));
  const struct {
    const char* name;
    StandardView v;
    QKeySequence key;
  } standard[] = {{"Front", StandardView::Front, QKeySequence(Qt::KeypadModifier | Qt::Key_1)},
                  {"Back", StandardView::Back,
                   QKeySequence(Qt::ControlModifier | Qt::KeypadModifier | Qt::Key_1)},
                  {"Right", StandardView::Right, QKeySequence(Qt::KeypadModifier | Qt::Key_3)},
                  {"Left", StandardView::Left,
                   QKeySequence(Qt::ControlModifier | Qt::KeypadModifier | Qt::Key_3)},
                  {"Top", StandardView::Top, QKeySequence(Qt::KeypadModifier | Qt::Key_7)},
                  {"Bottom", StandardView::Bottom,
                   QKeySequence(Qt::ControlModifier | Qt::KeypadModifier | Qt::Key_7)}};
  for (const auto& s : standard) {
    const StandardView v = s.v;
    QAction* a =
        views->addAction(tr(s.name), s.key, this, [this, v] { viewport_->standard_view(v); });
    Q_UNUSED(a);
  }
  perspective_action_ =
      view->addAction(tr("&Perspective"), QKeySequence(Qt::KeypadModifier | Qt::Key_5), this,
                      [this](bool on) { viewport_->set_perspective(on); });
  perspective_action_->setCheckable(true);
  view->addSeparator();
  compare_action_ = view->addAction(tr("&Compare Methods"), QKeySequence(Qt::Key_C), this,
                                    &MainWindow::set_compare);
  compare_action_->setCheckable(true);
  outline_action_ = view->addAction(tr("Compare &Outlines"), QKeySequence(Qt::Key_O), this,
                                    [this](bool on) { compare_->set_outlines(on); });
  outline_action_->setCheckable(true);
  outline_action_->setChecked(true);
  QAction* gizmos =
      view->addAction(tr("Show &Gizmos"), QKeySequence(Qt::Key_H), this, [this](bool on) {
        viewport_->set_gizmos_visible(on);
        compare_->projected()->set_gizmos_visible(on);
      });
  gizmos->setCheckable(true);
  gizmos->setChecked(true);
  view->addSeparator();
  panels_menu_ = view->addMenu(tr("&Panels"));
  for (QDockWidget* d : findChildren<QDockWidget*>())
    panels_menu_->addAction(d->toggleViewAction());
  view->addAction(tr("&Reset Layout"), this, [this] {
    QSettings().remove("window/state");
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
      d->setFloating(false);
      d->show();
    }
  });

  QMenu* time = menuBar()->addMenu(tr("T&imeline"));
  for (QAction* a : timeline_->transport_actions())
    time->addAction(a);
  time->addSeparator();
  time->addAction(tr("&Insert Key"), QKeySequence(Qt::Key_I), this, [this] { insert_key(); })
      ->setToolTip(tr("Key the field under the cursor, or over the view the layer's placement"));
  time->addAction(tr("&Delete Key"), QKeySequence(Qt::ALT | Qt::Key_I), this,
                  [this] { delete_key(); });
  time->addAction(tr("Key &Light"), QKeySequence(Qt::SHIFT | Qt::Key_L), this, [this] {
    if (!document_.has_model()) return;
    document_.insert_keys(tr("Key Light"), {ChannelId::light()});
    statusBar()->showMessage(tr("Keyed the light on frame %1").arg(document_.frame()), 4000);
  });
  time->addAction(tr("Key &Camera"), QKeySequence(Qt::SHIFT | Qt::Key_K), this, [this] {
    if (!document_.has_model()) return;
    document_.insert_camera_key(camera_state(viewport_->camera()));
    statusBar()->showMessage(tr("Keyed the camera on frame %1").arg(document_.frame()), 4000);
  });
  time->addSeparator();
  time->addAction(timeline_->auto_key_action());

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  auto* group = new QActionGroup(this);
  const struct {
    Tool tool;
    QKeySequence key;
    const char* tip;
  } tool_list[] = {
      {Tool::Move, QKeySequence(Qt::Key_W),
       "Drag a highlight over the surface; drag its ring to rotate, its handles to scale"},
      {Tool::Rotate, QKeySequence(Qt::Key_E),
       "Drag a highlight to turn it about its projector's axis"},
      {Tool::Scale, QKeySequence(Qt::Key_R),
       "Drag a highlight to scale it; Shift+wheel, Ctrl+wheel and Alt+wheel also scale"},
      {Tool::PickRegion, QKeySequence(Qt::Key_G),
       "Click a part of the model: the layer lives on that piece"},
      {Tool::PaintRegion, QKeySequence(Qt::Key_B),
       "Paint the faces the layer lives on; Ctrl erases, Ctrl+wheel sizes the brush"},
      {Tool::PaintTexture, QKeySequence(Qt::Key_P),
       "Paint into the layer's texture on the model; Ctrl+wheel sizes the brush"}};
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("ToolsBar");
  bar->setMovable(false);
  for (const auto& t : tool_list) {
    const Tool tool = t.tool;
    QAction* a = tools->addAction(tool_name(tool), t.key, this, [this, tool] { set_tool(tool); });
    a->setCheckable(true);
    a->setToolTip(QString("%1 (%2): %3").arg(tool_name(tool), t.key.toString(), tr(t.tip)));
    group->addAction(a);
    bar->addAction(a);
    tool_actions_[tool] = a;
  }
  tool_actions_[Tool::Move]->setChecked(true);
  bar->addSeparator();
  bar->addAction(compare_action_);
  tools->addSeparator();
  tools->addAction(tr("Smaller Brush"), QKeySequence(Qt::Key_BracketLeft), this, [this] {
    brush_.radius = std::max(2.f, brush_.radius / 1.2f);
    brush_resized();
  });
  tools->addAction(tr("Larger Brush"), QKeySequence(Qt::Key_BracketRight), this, [this] {
    brush_.radius = std::min(400.f, brush_.radius * 1.2f);
    brush_resized();
  });
  tools->addAction(tr("Texture &Painter"), QKeySequence(Qt::CTRL | Qt::Key_P), this,
                   &MainWindow::show_painter);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Controls"), QKeySequence::HelpContents, this, &MainWindow::show_controls);
  help->addAction(tr("&About Glint Studio"), this, &MainWindow::show_about);
  refresh_recent();
}

void MainWindow::set_tool(Tool tool) {
  for (StudioViewport* v : {viewport_, compare_->projected()})
    v->set_tool(tool);
  if (QAction* a = tool_actions_[tool]) a->setChecked(true);
  statusBar()->showMessage(tr("%1 tool").arg(tool_name(tool)), 2500);
}

void MainWindow::set_compare(bool on) {
  central_->setCurrentIndex(on ? 1 : 0);
  compare_action_->setChecked(on);
  if (on) {
    // The panes share the camera framed for the single view, twice as wide: frame the model in
    // a pane once the panes have their size.
    QTimer::singleShot(0, this, [this] {
      if (central_->currentIndex() == 1) compare_->projected()->frame_all();
    });
    compare_->measure();
  }
  iou_label_->setVisible(on && compare_->last().has_value());
  (on ? compare_->projected() : viewport_)->update();
}

void MainWindow::brush_resized() {
  painter_->sync_brush_controls();
  viewport_->refresh_brush();
}

void MainWindow::show_painter() {
  painter_dock_->show();
  painter_dock_->raise();
}

void MainWindow::restore_settings() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

void MainWindow::save_settings() {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

void MainWindow::show_error(const QString& title, const QString& text) {
  last_error_ = title + ": " + text;
  if (error_sink_) {
    error_sink_(title, text);
    return;
  }
  QMessageBox::critical(this, title, text);
}

bool MainWindow::confirm_discard() {
  if (!document_.modified()) return true;
  if (error_sink_) return true;  // unattended: never block on a question
  const auto answer = QMessageBox::warning(
      this, tr("Unsaved changes"),
      tr("%1 has unsaved changes. Save them first?")
          .arg(QString::fromStdString(document_.sidecar_path().filename().string())),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  return true;
}

// The Open dialog's filters: every mesh format Glint reads, in either case (file names on Linux
// are case-sensitive, Glint's readers are not), and highlight documents.
QString MainWindow::open_filters() {
  QStringList meshes;
  for (const std::string& ext : mesh_file_extensions()) {
    const QString e = QString::fromStdString(ext);
    meshes << "*" + e << "*" + e.toUpper();
  }
  const QString documents = "*.glint.json *.GLINT.JSON";
  return QObject::tr(
             "Characters and documents (%1 %2);;Meshes (%1);;Highlight documents (%2);;"
             "All files (*)")
      .arg(meshes.join(' '), documents);
}

void MainWindow::open_dialog() {
  QSettings settings;
  const QString f = QFileDialog::getOpenFileName(
      this, tr("Open Character"), settings.value("paths/open").toString(), open_filters());
  if (f.isEmpty()) return;
  settings.setValue("paths/open", QFileInfo(f).absolutePath());
  open(std::filesystem::path(f.toStdString()));
}

void MainWindow::open(const std::filesystem::path& file,
                      const std::optional<std::filesystem::path>& sidecar) {
  if (!confirm_discard()) return;
  statusBar()->showMessage(tr("Opening %1…").arg(QString::fromStdString(file.filename().string())));
  progress_->setValue(0);
  progress_->setFormat(tr("Opening  %p%"));
  progress_->show();
  cancel_->show();
  loader_.start(file, sidecar);
}

void MainWindow::open_demo() {
  const std::filesystem::path demo = GLINT_DEMO_MODEL;
  std::error_code ec;
  if (!std::filesystem::exists(demo, ec)) {
    show_error(tr("No demo character"),
               tr("%1 is missing. Run scripts/setup.sh to fetch the test models.")
                   .arg(QString::fromStdString(demo.string())));
    return;
  }
  // The demo starts fresh in a folder of its own, with its own copy of the model: its document
  // is neither read from nor saved next to the shared model, and names the copy relatively.
  const std::filesystem::path folder = demo_folder();
  const std::filesystem::path model = folder / demo.filename();
  const std::filesystem::path sidecar = folder / "bear.glint.json";
  std::filesystem::create_directories(folder, ec);
  std::filesystem::remove(sidecar, ec);
  std::filesystem::copy_file(demo, model, std::filesystem::copy_options::overwrite_existing, ec);
  open(ec ? demo : model, sidecar);
}

void MainWindow::model_loaded(std::shared_ptr<LoadedModel> loaded) {
  progress_->hide();
  cancel_->hide();
  auto model = std::make_unique<LoadedModel>(std::move(*loaded));
  const bool from_sidecar = model->highlights.has_value();
  std::optional<CameraState> from_sidecar_camera;
  HighlightDocument highlights = from_sidecar ? *model->highlights : starter_document();
  const QString problem = QString::fromStdString(model->sidecar_problem);
  QStringList warnings = [&] {
    QStringList w;
    for (const std::string& s : model->report.warnings)
      w << QString::fromStdString(s);
    return w;
  }();
  const QString path = QString::fromStdString(model->path.string());
  const QString summary = tr("%1 · %2 vertices · %3 triangles · loaded in %4 ms, curvature %5 ms")
                              .arg(QString::fromStdString(model->path.filename().string()))
                              .arg(model->surface->mesh().vertex_count())
                              .arg(model->surface->mesh().face_count())
                              .arg(model->load_ms, 0, 'f', 0)
                              .arg(model->curvature_ms, 0, 'f', 0);
  document_.adopt(std::move(model), std::move(highlights));
  model_label_->setText(summary);
  if (restoring_) {
    // The autosaved work over the document on disk, one undo step away from it.
    const RecoveryRecord r = std::move(*restoring_);
    restoring_.reset();
    for (const RecoveryRecord::Texture& t : r.textures) {
      try {
        // A file imported from outside the folder is copied beside the document on save, as
        // after an import; the others were painted and are unsaved.
        document_.textures().put(t.id, read_png(t.file), !TextureStore::outside_folder(t.id));
      } catch (const std::exception& e) {
        warnings << tr("autosaved texture %1: %2")
                        .arg(QString::fromStdString(t.id), QString::fromUtf8(e.what()));
      }
    }
    HighlightDocument recovered = r.document;
    recovered.model_file = document_.highlights().model_file;
    recovered.model_sha256 = document_.highlights().model_sha256;
    document_.edit_keys(tr("Restore Autosaved Work"),
                        [&](HighlightDocument& d) { d = std::move(recovered); });
    remove_recovery(r.folder);
    from_sidecar_camera = r.document.camera;
  }
  // A texture that cannot be drawn (an unknown built-in, a missing or broken PNG) is named; its
  // layer draws nothing until another texture is chosen, the rest of the document draws.
  for (const HighlightLayer& l : document_.highlights().layers)
    if (l.method == HighlightMethod::ProjectedTexture && !document_.textures().find(l.texture))
      warnings << tr("layer \"%1\": %2; it draws nothing until another texture is chosen")
                      .arg(QString::fromStdString(l.name),
                           QString::fromStdString(document_.textures().error(l.texture)));
  if (from_sidecar_camera) {
    apply_camera_state(viewport_->camera(), *from_sidecar_camera);
    viewport_->camera_moved();
  } else if (from_sidecar) {
    apply_camera_state(viewport_->camera(), document_.shown().camera);
    viewport_->camera_moved();
  } else {
    viewport_->standard_view(StandardView::Front);
  }
  // Every file the artist opens is a recent file, wherever it lies, except the demo's copy.
  if (!path.startsWith(QString::fromStdString(demo_folder().string()))) add_recent(path);
  statusBar()->showMessage(tr("Opened %1").arg(path), 4000);
  if (!problem.isEmpty())
    show_error(tr("Highlight document not read"),
               tr("%1\n\nThe model opened with a new document; the old file is kept as .unreadable "
                  "when you save.")
                   .arg(problem));
  else if (!warnings.isEmpty())
    statusBar()->showMessage(warnings.join("; "), 8000);
  // The status message gives way to the next one; the count stays until another document opens.
  problems_label_->setVisible(!warnings.isEmpty());
  problems_label_->setText(warnings.size() == 1
                               ? tr("⚠ 1 problem in the files")
                               : tr("⚠ %1 problems in the files").arg(warnings.size()));
  problems_label_->setToolTip(warnings.join("\n"));
  Q_EMIT document_ready();
}

void MainWindow::load_failed(const QString& file, const QString& reason) {
  restoring_.reset();
  progress_->hide();
  cancel_->hide();
  statusBar()->showMessage(tr("Could not open %1").arg(file), 6000);
  show_error(tr("Cannot open file"), tr("%1\n\n%2").arg(file, reason));
  Q_EMIT document_ready();
}

bool MainWindow::save() {
  if (!document_.has_model()) return false;
  return save_as(document_.sidecar_path());
}

bool MainWindow::save_as(const std::filesystem::path& sidecar) {
  if (!document_.has_model()) return false;
  try {
    const std::vector<std::string> missing =
        document_.save(sidecar, camera_state(viewport_->camera()));
    if (missing.empty())
      statusBar()->showMessage(tr("Saved %1").arg(QString::fromStdString(sidecar.string())), 4000);
    else
      statusBar()->showMessage(tr("Saved %1; %2 texture(s) it names are missing, first %3")
                                   .arg(QString::fromStdString(sidecar.string()))
                                   .arg(missing.size())
                                   .arg(QString::fromStdString(missing.front())),
                               10000);
    update_title();
    return true;
  } catch (const InputError& e) {
    show_error(tr("Cannot save"),
               tr("%1\n\n%2\n\nNothing was lost: the document is still open.")
                   .arg(QString::fromStdString(e.file()), QString::fromStdString(e.detail())));
  } catch (const std::exception& e) {
    show_error(tr("Cannot save"),
               QString::fromStdString(sidecar.string()) + "\n\n" + QString::fromUtf8(e.what()));
  }
  return false;
}

void MainWindow::add_recent(const QString& given) {
  // Canonical and absolute: a relative path would mean another file from another folder.
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(
      std::filesystem::absolute(std::filesystem::path(given.toStdString()), ec), ec);
  const QString file = ec ? given : QString::fromStdString(canonical.string());
  QSettings settings;
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(file);
  recent.prepend(file);
  while (recent.size() > kMaxRecent)
    recent.removeLast();
  settings.setValue("recent", recent);
  refresh_recent();
}

void MainWindow::refresh_recent() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent").toStringList();
  for (const QString& f : recent)
    recent_menu_
        ->addAction(QFileInfo(f).fileName(), this,
                    [this, f] { open(std::filesystem::path(f.toStdString())); })
        ->setToolTip(f);
  if (recent.isEmpty())
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  else {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear List"), this, [this] {
      QSettings().remove("recent");
      refresh_recent();
    });
  }
}

void MainWindow::update_title() {
  QString name = tr("Untitled");
  if (document_.has_model())
    name = QString::fromStdString(document_.sidecar_path().filename().string());
  setWindowTitle(tr("%1[*] — Glint Studio").arg(name));
  setWindowModified(document_.modified());
}

void MainWindow::update_unlit_layers() {
  if (!document_.has_model()) return;
  const auto& layers = document_.shown().layers;
  std::vector<bool> unlit(layers.size(), false);
  QString first;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (layers[i].method != HighlightMethod::ProjectedTexture || !layers[i].visible) continue;
    const SolvedLayer* s = viewport_->scene().solved_layer(int(i));
    unlit[i] = !s || !s->found;
    if (unlit[i] && first.isEmpty()) first = QString::fromStdString(layers[i].name);
  }
  const bool changed = unlit != unlit_layers_;
  unlit_layers_ = unlit;
  layers_->set_unlit(std::move(unlit));
  if (changed && !first.isEmpty())
    statusBar()->showMessage(
        tr("Layer \"%1\" has no lit point in its region for this light and view").arg(first), 6000);
}

void MainWindow::update_stats(double frame_ms) {
  if (sender() == viewport_) update_unlit_layers();
  SceneController& scene =
      (central_->currentIndex() == 0 ? viewport_ : compare_->projected())->scene();
  const FrameStats& s = scene.stats();
  // Frames per second over the last second while frames keep coming (a drag, an orbit); a
  // lone frame only has its render time.
  if (!frame_clock_.isValid()) frame_clock_.start();
  const qint64 now = frame_clock_.elapsed();
  recent_frames_.push_back(now);
  while (!recent_frames_.empty() && recent_frames_.front() < now - 1000)
    recent_frames_.pop_front();
  if (timeline_->playing()) {
    // Playback reports its own rate (the document's, and what was really shown).
  } else if (recent_frames_.size() >= 5)
    fps_label_->setText(
        tr("%1 fps · render %2 ms").arg(recent_frames_.size()).arg(frame_ms, 0, 'f', 1));
  else
    fps_label_->setText(tr("render %1 ms").arg(frame_ms, 0, 'f', 1));
  const double fraction = s.faces ? 100.0 * double(s.solved) / double(s.faces) : 0;
  // A keyed shot is tracked frame by frame (its searches are inside the tracking).
  const QString solved = s.faces ? tr(" · solved %1 %").arg(fraction, 0, 'f', 3)
                                 : tr(" · tracked to frame %1").arg(document_.frame());
  const BackgroundShot* posing = scene.background();
  if (s.pending && posing && !posing->error().empty())
    stage_label_->setText(tr("posing failed: %1").arg(QString::fromStdString(posing->error())));
  else if (s.pending)
    stage_label_->setText(tr("posing frame %1…").arg(document_.frame()));
  else
    stage_label_->setText(tr("search %1 ms%2%3")
                              .arg(s.search_ms, 0, 'f', 2)
                              .arg(s.searched ? QString() : tr(" (cached)"))
                              .arg(solved));
  stage_label_->setToolTip(
      tr("Maximal-intensity search (reruns only when the light, camera or regions change) and the "
         "share of faces that reached the solve"));
}

QString MainWindow::status_text() const {
  return fps_label_->text() + " | " + stage_label_->text() + " | " + iou_label_->text();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride) {
    const auto* key = static_cast<QKeyEvent*>(event);
    const int k = key->key();
    const bool navigation = k == Qt::Key_Up || k == Qt::Key_Down || k == Qt::Key_Left
                            || k == Qt::Key_Right || k == Qt::Key_Home || k == Qt::Key_End
                            || k == Qt::Key_Space || k == Qt::Key_PageUp || k == Qt::Key_PageDown;
    if (navigation && key->modifiers() == Qt::NoModifier) {
      for (QObject* w = watched; w; w = w->parent())
        if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QAbstractSlider*>(w)
            || qobject_cast<QAbstractItemView*>(w) || qobject_cast<QComboBox*>(w)
            || qobject_cast<QLineEdit*>(w)) {
          event->accept();  // the widget's own key, not the timeline's
          return true;
        }
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirm_discard()) {
    event->ignore();
    return;
  }
  save_settings();
  autosave_->discard();  // a clean exit leaves nothing to recover
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString f = url.toLocalFile();
    if (is_model_name(f) || is_sidecar_name(f) || f.endsWith(".png", Qt::CaseInsensitive)) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString f = url.toLocalFile();
    if (f.endsWith(".png", Qt::CaseInsensitive)) {
      library_->import_file(f);
    } else if (is_model_name(f) || is_sidecar_name(f)) {
      open(std::filesystem::path(f.toStdString()));
      break;
    }
  }
  event->acceptProposedAction();
}

void MainWindow::show_controls() {
  QMessageBox::information(
      this, tr("Controls"),
      tr("<b>View</b><br>Orbit: middle drag, Alt+left drag, or left drag on empty space<br>"
         "Pan: Shift+middle drag or Alt+middle drag<br>Zoom: wheel, right drag or Ctrl+middle "
         "drag<br>"
         "Frame all: F · Front/Right/Top: numpad 1/3/7 (Ctrl: opposite) · Perspective: numpad "
         "5<br><br>"
         "<b>Highlights</b><br>Move: drag the highlight (W)<br>Rotate: drag the ring, Ctrl+drag, "
         "or the Rotate tool (E); Shift snaps to 15°<br>"
         "Scale: drag the handles, the Scale tool (R), Shift+wheel (both), Ctrl+wheel (U), "
         "Alt+wheel (V)<br>"
         "Light: drag the disc at the upper right (Ctrl: behind)<br><br>"
         "<b>Regions and painting</b><br>Pick part: G · Paint faces: B (Ctrl erases) · Paint "
         "texture on the model: P<br>"
         "Brush size: [ and ] or Ctrl+wheel · Texture painter: Ctrl+P<br><br>"
         "<b>Layers</b><br>Add: Shift+A · Remove: Delete · Solo: S · Compare methods: C · "
         "Outlines: O · Gizmos: H<br><br>"
         "<b>Timeline</b><br>Play/pause: Space · Frame: ←/→ · Key: ↓/↑ · Start/end: Home/End<br>"
         "Insert key: I (over a field: that field; over the view: the layer's placement) · "
         "Delete key: Alt+I · Key light: Shift+L · Key camera: Shift+K<br>"
         "Dope sheet: click or box-select keys, drag to move, Delete, Ctrl+C/Ctrl+V, right "
         "click for interpolation"));
}

void MainWindow::show_about() {
  QMessageBox::about(
      this, tr("About Glint Studio"),
      tr("<b>Glint Studio %1</b><br>Stylized highlights for toon-shaded characters: projected "
         "highlight textures placed by the maximal-intensity point and the principal curvature, "
         "and "
         "halfway-vector highlights (Anjyo &amp; Hiramitsu).")
          .arg(GLINT_VERSION));
}

}  // namespace glint::ui
