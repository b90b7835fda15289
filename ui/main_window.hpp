#pragma once
// Glint Studio's main window: the viewport (or the side-by-side compare view) in the middle,
// dockable panels around it, menus and shortcuts, recent files, drag-and-drop, loading with
// progress and cancel, and the status bar's frame figures. Layout and recent files persist.

#include <deque>
#include <filesystem>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QMainWindow>

#include "document/autosave.hpp"
#include "document/mesh_loader.hpp"
#include "document/studio_document.hpp"
#include "painter/brush.hpp"
#include "viewport/studio_viewport.hpp"

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QToolButton;

namespace glint::ui {

class CompareView;
class LayersPanel;
class PropertiesPanel;
class ScenePanel;
class TextureLibraryPanel;
class TexturePainter;
class TimelinePanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  MainWindow();
  ~MainWindow() override;

  // Opens a model or a sidecar off the UI thread; the current document stays until it is ready.
  void open(const std::filesystem::path& file,
            const std::optional<std::filesystem::path>& sidecar = {});
  // The document Studio starts with: the demo character and one highlight placed on it.
  void open_demo();
  bool save();
  bool save_as(const std::filesystem::path& sidecar);

  StudioDocument& document() { return document_; }
  MeshLoader& loader() { return loader_; }
  StudioViewport* viewport() const { return viewport_; }
  CompareView* compare_view() const { return compare_; }
  LayersPanel* layers_panel() const { return layers_; }
  PropertiesPanel* properties_panel() const { return properties_; }
  TexturePainter* painter() const { return painter_; }
  TextureLibraryPanel* texture_library() const { return library_; }
  TimelinePanel* timeline() const { return timeline_; }
  // Insert Key (I): keys what the cursor is over (key_context.hpp) — `hovered`, or the widget
  // under the mouse pointer; Alt+I removes those keys on the current frame. Returns the channels
  // keyed or unkeyed.
  std::vector<ChannelId> insert_key(QWidget* hovered = nullptr);
  std::vector<ChannelId> delete_key(QWidget* hovered = nullptr);
  Autosave& autosave() { return *autosave_; }
  QAction* undo_action() const { return undo_action_; }
  // After a crash: asks whether to restore the newest recovery record a Studio that no longer
  // runs left behind (autosave.hpp). True when a restore was started.
  bool offer_recovery();
  // Opens the record's model and puts the autosaved document and textures in place, as one undo
  // step over the document on disk; the record then belongs to this Studio.
  bool restore_recovery(const RecoveryRecord& record);
  QProgressBar* progress_bar() const { return progress_; }
  // "N problems" in the status bar while the open document has any; the tooltip lists them.
  QLabel* problems_label() const { return problems_label_; }
  // The Open dialog's filters: every format Glint reads, in either case.
  static QString open_filters();
  void set_compare(bool on);
  void show_painter();
  void set_tool(Tool tool);
  // When set, errors are written here instead of shown in dialogs (tests, --screenshot).
  void set_error_sink(std::function<void(const QString& title, const QString& text)> sink) {
    error_sink_ = std::move(sink);
  }
  QString last_error() const { return last_error_; }
  QString status_text() const;

 Q_SIGNALS:
  void document_ready();  // a model was opened (or failed to open: then the old one stays)

 protected:
  void closeEvent(QCloseEvent* event) override;
  // Arrow keys, Home, End and Space go to the field, list or slider that has focus; the
  // timeline's shortcuts take them everywhere else.
  bool eventFilter(QObject* watched, QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  // After [ or ]: the painter's Size field and the circle on the model show the new size.
  void brush_resized();
  void build_actions();
  void build_docks();
  void restore_settings();
  void save_settings();
  void show_error(const QString& title, const QString& text);
  bool confirm_discard();
  void open_dialog();
  void model_loaded(std::shared_ptr<LoadedModel> model);
  void load_failed(const QString& file, const QString& reason);
  void add_recent(const QString& file);
  void refresh_recent();
  void update_title();
  void update_stats(double frame_ms);
  void update_unlit_layers();
  void show_controls();
  void frame_changed();
  void show_about();

  StudioDocument document_;
  MeshLoader loader_;
  BrushSettings brush_;
  QStackedWidget* central_ = nullptr;
  StudioViewport* viewport_ = nullptr;
  CompareView* compare_ = nullptr;
  LayersPanel* layers_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  ScenePanel* scene_ = nullptr;
  TextureLibraryPanel* library_ = nullptr;
  TexturePainter* painter_ = nullptr;
  TimelinePanel* timeline_ = nullptr;
  QAction* undo_action_ = nullptr;
  std::unique_ptr<Autosave> autosave_;
  std::optional<RecoveryRecord> restoring_;
  QDockWidget* painter_dock_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* panels_menu_ = nullptr;
  QAction* compare_action_ = nullptr;
  QAction* outline_action_ = nullptr;
  QAction* perspective_action_ = nullptr;
  std::map<Tool, QAction*> tool_actions_;
  QLabel *fps_label_, *stage_label_, *iou_label_, *model_label_;
  int last_drawn_frame_ = -(1 << 30);  // the last frame playback counted as shown
  QLabel* problems_label_;  // what the open document's files got wrong, until the next open
  QProgressBar* progress_;
  QToolButton* cancel_;
  std::function<void(const QString&, const QString&)> error_sink_;
  QString last_error_;
  QElapsedTimer frame_clock_;
  std::deque<qint64> recent_frames_;  // milliseconds on frame_clock_
  std::vector<bool> unlit_layers_;    // layers with no lit maximum, as last shown
};

}  // namespace glint::ui
