// Drives Glint Studio's real window under X (Xvfb in CI): every check reads the document's values
// and the pixels of the viewport's framebuffer.

#include <cmath>
#include <filesystem>
#include <fstream>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QPainter>
#include <QProcess>
#include <QProcessEnvironment>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>
#include <glm/geometric.hpp>

#include "glint/io/document_check.hpp"
#include "glint/io/mesh_io.hpp"
#include "glint/io/sidecar.hpp"
#include "glint/render/camera_navigation.hpp"
#include "glint/render/highlight_textures.hpp"
#include "glint/shot/document_keys.hpp"

#include "compare/compare_view.hpp"
#include "document/autosave.hpp"
#include "painter/texture_canvas.hpp"
#include "painter/texture_painter.hpp"
#include "panels/layers_panel.hpp"
#include "panels/properties_panel.hpp"
#include "panels/texture_library_panel.hpp"
#include "panels/widgets.hpp"
#include "shapes.hpp"
#include "studio_fixture.hpp"
#include "theme.hpp"
#include "timeline/dope_sheet.hpp"
#include "timeline/timeline_panel.hpp"

using namespace glint;
using namespace glint::test;
using glint::ui::ProjectorGizmo;

namespace {

const std::filesystem::path kBear = std::filesystem::path(GLINT_MODELS_DIR) / "cgal/bear.off";
const std::filesystem::path kBadData = std::filesystem::path(GLINT_TEST_DATA_DIR) / "bad";

double distance(QPointF a, QPointF b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Two smooth keys are flat at both ends: the way from the first to the second at `frame` is
// 3t² − 2t³.
double smooth_between(int first, int last, int frame) {
  const double t = double(frame - first) / double(last - first);
  return t * t * (3 - 2 * t);
}

// For a failure message: where a highlight is and where it should be.
QString seen_and_predicted(QPointF seen, QPointF predicted) {
  return QString("at (%1, %2), predicted (%3, %4)")
      .arg(seen.x())
      .arg(seen.y())
      .arg(predicted.x())
      .arg(predicted.y());
}

// Pixels of the character: the toon colour is warm (red above blue), the background gradient
// and the outlines are cool or grey.
std::size_t model_pixels(const QImage& frame) {
  std::size_t n = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const QRgb c = frame.pixel(x, y);
      n += qRed(c) > qBlue(c) + 12;
    }
  return n;
}

// The bear scaled and moved into a file of its own (a model in other units).
std::filesystem::path write_placed_bear(const std::filesystem::path& file, float scale,
                                        const glm::vec3& offset) {
  TriangleMesh mesh = load_mesh(kBear).mesh;
  for (glm::vec3& p : mesh.positions)
    p = p * scale + offset;
  save_mesh_off(mesh, file);
  return file;
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return std::size_t(-1);
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    n += std::memcmp(&a.rgba[i], &b.rgba[i], 4) != 0;
  return n;
}

}  // namespace

class StudioTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir scratch_;
  std::filesystem::path dir() const { return scratch_.path().toStdString(); }
  // The bear with a fresh document saved in the scratch folder.
  bool open_bear(StudioFixture& f, const char* name = "bear.glint.json") {
    return f.open(kBear, dir() / name);
  }
  // The leaping character (Head and Sword) playing its clip "Leap" with nothing keyed, its layer
  // a green marker on the Sword's material, seen along −z at both places of the Sword. False
  // when a step failed.
  bool play_the_leap(StudioFixture& f) {
    if (!f.open(write_leaping_character(dir()), dir() / "leap.glint.json")) return false;
    f.mark_layer(0);
    f.document().edit_layer(0, "Region", [&](HighlightLayer& l) {
      l.region = part_region(f.document().model().scene, "Steel");
    });
    auto* clip = f.window().findChild<QComboBox*>("Clip");
    if (!clip || !clip->isVisibleTo(&f.window())) return false;
    const int leap = clip->findData(QString("Leap"));
    if (leap <= 0) return false;
    clip->setCurrentIndex(leap);
    Q_EMIT clip->activated(leap);
    CameraState view;
    view.position = {0, 2, 20};
    view.focal_point = {0, 2, 0};
    view.parallel_scale = 4;
    apply_camera_state(f.viewport().camera(), view);
    f.viewport().camera_moved();
    return f.document().highlights().timeline.clip == "Leap";
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(scratch_.isValid());
    QVERIFY2(std::filesystem::exists(kBear), "run scripts/fetch-models.sh");
  }

  void opensDemoWithOneLayerPlaced() {
    StudioFixture f;
    f.window().open_demo();
    f.window().loader().wait(120000);
    QVERIFY(f.document().has_model());
    QCOMPARE(f.document().highlights().layers.size(), std::size_t(1));
    f.mark_layer(0);
    const Blob blob = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY2(blob.pixels > 100, qPrintable(QString("highlight pixels: %1").arg(blob.pixels)));
    QVERIFY(f.viewport().projector_gizmo().has_value());
  }

  void dragMovesHighlightOverSurfaceAndUndoRestores() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    const Blob before = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY(before.pixels > 100);
    const ProjectorGizmo g0 = *f.viewport().projector_gizmo();
    // The rendered highlight is where the gizmo says (the star is symmetric about its centre).
    QVERIFY2(distance(before.centroid, qt(g0.center)) < 3.0, "highlight not under its gizmo");

    const QPointF from = qt(g0.center), to = from + QPointF(36, 24);
    drag(&f.viewport(), from, to);
    const ProjectorOffsets& o = f.document().highlights().layers[0].offsets;
    QVERIFY(std::abs(o.translate_u) + std::abs(o.translate_v) > 0.05f);
    QCOMPARE(f.document().undo_stack()->count(), 1);  // one drag, one step

    const Blob after = green_blob(f.grab(), f.viewport().pixel_ratio());
    const ProjectorGizmo g1 = *f.viewport().projector_gizmo();
    // Pixels follow the projector's centre exactly ...
    QVERIFY2(distance(after.centroid, qt(g1.center)) < 3.0,
             "highlight pixels did not follow the projector");
    QVERIFY(distance(after.centroid, before.centroid) > 20.0);
    // ... and the centre follows the cursor, up to the surface's bend over the move: the
    // translation is the grabbed point's motion projected into the projector's plane.
    QVERIFY2(distance(qt(g1.center), to) < 0.35 * distance(from, to),
             qPrintable(QString("centre %1,%2 cursor %3,%4")
                            .arg(g1.center.x)
                            .arg(g1.center.y)
                            .arg(to.x())
                            .arg(to.y())));

    f.document().undo_stack()->undo();
    QCOMPARE(f.document().highlights().layers[0].offsets, ProjectorOffsets{});
    const Blob undone = green_blob(f.grab(), f.viewport().pixel_ratio());
    QCOMPARE(undone.pixels, before.pixels);
    QVERIFY(distance(undone.centroid, before.centroid) < 0.01);
    f.document().undo_stack()->redo();
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.translate_u - o.translate_u)
            < 1e-6f);
  }

  void rotateWithRingAndModifierDrag() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    const QImage before = f.grab();
    const ProjectorGizmo g = *f.viewport().projector_gizmo();
    // A quarter turn counter-clockwise on screen along the ring.
    const QPointF c = qt(g.center);
    const QPointF start = c + QPointF(g.ring_radius, 0), end = c + QPointF(0, -g.ring_radius);
    drag(&f.viewport(), start, end);
    const float rotation = f.document().highlights().layers[0].offsets.rotation;
    QVERIFY2(std::abs(std::abs(rotation) - float(M_PI / 2)) < 0.02f,
             qPrintable(QString::number(rotation)));
    // The texture turns the way the cursor did, as the viewer sees it.
    QCOMPARE(rotation > 0, g.orientation > 0);
    const QImage turned = f.grab();
    QVERIFY(changed_pixels(before, turned) > 50);  // a star is not symmetric under 90°
    QCOMPARE(green_blob(turned).pixels > 0, true);

    f.document().undo_stack()->undo();
    QCOMPARE(f.document().highlights().layers[0].offsets.rotation, 0.f);
    QCOMPARE(changed_pixels(before, f.grab(), 0), std::size_t(0));

    // Ctrl+drag on the footprint rotates too (any tool).
    const QPointF body = c + QPointF(6, 0);
    drag(&f.viewport(), body, c + QPointF(0, -6), Qt::LeftButton, Qt::ControlModifier);
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.rotation) > 0.5f);
    QCOMPARE(f.document().highlights().layers[0].offsets.translate_u, 0.f);
  }

  void scaleWithHandlesAndWheel() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    const Blob before = green_blob(f.grab(), f.viewport().pixel_ratio());
    const ProjectorGizmo g = *f.viewport().projector_gizmo();
    const QPointF c = qt(g.center), corner = qt(g.handle_uniform);
    drag(&f.viewport(), corner, c + 1.5 * (corner - c));
    const ProjectorOffsets o = f.document().highlights().layers[0].offsets;
    QVERIFY2(std::abs(o.scale_u - 1.5f) < 0.02f && std::abs(o.scale_v - 1.5f) < 0.02f,
             qPrintable(QString("%1 %2").arg(o.scale_u).arg(o.scale_v)));
    const Blob bigger = green_blob(f.grab(), f.viewport().pixel_ratio());
    // Area grows with the square of the scale on a gently curved patch (±20 % for the bend).
    const double ratio = double(bigger.pixels) / double(before.pixels);
    QVERIFY2(std::abs(ratio - 2.25) < 0.45, qPrintable(QString::number(ratio)));
    f.document().undo_stack()->undo();

    // One axis alone.
    const ProjectorGizmo g2 = *f.viewport().projector_gizmo();
    const QPointF hu = qt(g2.handle_u);
    drag(&f.viewport(), hu, c + 2.0 * (hu - qt(g2.center)));
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.scale_u - 2.f) < 0.03f);
    QCOMPARE(f.document().highlights().layers[0].offsets.scale_v, 1.f);
    f.document().undo_stack()->undo();

    // Shift+wheel scales both by 1.1 per notch, Ctrl+wheel u only.
    wheel(&f.viewport(), c, 2, Qt::ShiftModifier);
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.scale_u - 1.21f) < 1e-4f);
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.scale_v - 1.21f) < 1e-4f);
    wheel(&f.viewport(), c, -1, Qt::ControlModifier);
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.scale_u - 1.21f / 1.1f) < 1e-4f);
    QVERIFY(std::abs(f.document().highlights().layers[0].offsets.scale_v - 1.21f) < 1e-4f);
  }

  void numericFieldsEditTheSameValues() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    ui::SliderField* field = f.window().properties_panel()->field("translate_u");
    QVERIFY(field);
    field->spin_box()->setValue(0.5);
    QCOMPARE(f.document().highlights().layers[0].offsets.translate_u, 0.5f);
    drag(&f.viewport(), qt(f.viewport().projector_gizmo()->center),
         qt(f.viewport().projector_gizmo()->center) + QPointF(0, 30));
    QTRY_COMPARE(float(field->value()),
                 std::round(f.document().highlights().layers[0].offsets.translate_u * 1000) / 1000);
    f.document().undo_stack()->undo();
    f.document().undo_stack()->undo();
    QCOMPARE(field->value(), 0.0);
  }

  void brokenFilesShowTheReasonAndKeepTheDocument() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.document().edit_layer(0, "Rename", [](HighlightLayer& l) { l.name = "Kept"; });
    const HighlightDocument kept = f.document().highlights();
    std::vector<std::filesystem::path> broken;
    for (const char* name :
         {"truncated_faces.off", "nan.off", "huge_claim.ply", "no_faces.obj", "missing.obj"})
      broken.push_back(kBadData / name);
    // Malformed characters of assimp's own corpus.
    for (const char* name :
         {"RecursiveNodes/RecursiveNodes.gltf", "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
          "MissingBin/BoxTextured.gltf"})
      broken.push_back(std::filesystem::path(GLINT_MODELS_DIR) / "assimp/bad/glTF2" / name);
    for (const std::filesystem::path& bad : broken) {
      QVERIFY(!f.open(bad));
      QVERIFY(f.error_text.has_value());
      QVERIFY2(f.error_text->contains(QString::fromStdString(bad.filename().string())),
               qPrintable(*f.error_text));
      QVERIFY2(f.error_text->split("\n\n").value(1).size() > 5,
               qPrintable(*f.error_text));  // a reason
      QCOMPARE(f.document().model().path, kBear);
      QVERIFY(f.document().highlights() == kept);
      QVERIFY(f.document().modified());
      QVERIFY(green_blob(f.grab()).pixels == 0);  // still renders (the layer is not green)
    }
    // A broken highlight document: the model opens, the problem is named, nothing is overwritten.
    const std::filesystem::path model = dir() / "broken_doc.off";
    std::filesystem::copy_file(kBear, model, std::filesystem::copy_options::overwrite_existing);
    const std::filesystem::path sidecar = sidecar_path_for(model);
    {
      std::ofstream(sidecar)
          << "{\"format\": \"glint-highlights\", \"version\": 1, \"layers\": [tru";
    }
    QVERIFY(!f.open(model));
    QVERIFY2(f.error_text->contains("broken_doc.off.glint.json"), qPrintable(*f.error_text));
    QCOMPARE(f.document().model().path, model);
    QVERIFY(std::filesystem::file_size(sidecar) > 0);
  }

  void paintingInThePainterChangesTheTextureWithItsOwnUndo() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.window().show_painter();
    QApplication::processEvents();
    ui::TexturePainter* painter = f.window().painter();
    ui::TextureCanvas* canvas = painter->canvas();
    QVERIFY(canvas->isVisible());
    painter->brush().color = {1.f, 0.2f, 0.2f};
    painter->brush().radius = 10.f;
    const Image builtin = make_builtin_texture("star");
    const QRectF r = canvas->image_rect();
    drag(canvas, r.topLeft() + QPointF(r.width() * 0.1, r.height() * 0.1),
         r.topLeft() + QPointF(r.width() * 0.4, r.height() * 0.1));
    const std::string id = f.document().highlights().layers[0].texture;
    QVERIFY2(!ui::TextureStore::is_builtin(id), id.c_str());
    const Image painted = *f.document().textures().find(id);
    // A 10-pixel brush over 30 % of a 256-pixel texture: several hundred changed pixels.
    QVERIFY2(differing_pixels(painted, builtin) > 800,
             qPrintable(QString::number(differing_pixels(painted, builtin))));
    QVERIFY(f.document().textures().unsaved(id));
    // The toolbar keeps every action on it after a stroke: Undo stays "Undo" (the step's name
    // goes in the tooltip) instead of growing and pushing Clear into the overflow.
    QApplication::processEvents();
    auto* bar = painter->findChild<QToolBar*>();
    QVERIFY(bar);
    bool undo_found = false;
    for (QAction* a : bar->actions()) {
      if (a->isSeparator()) continue;
      QWidget* w = bar->widgetForAction(a);
      QVERIFY2(w && w->isVisible() && bar->rect().contains(w->geometry()), qPrintable(a->text()));
      if (a->text() != "Undo") continue;
      undo_found = true;
      QVERIFY2(a->isEnabled() && a->toolTip().contains("Brush Stroke"), qPrintable(a->toolTip()));
    }
    QVERIFY(undo_found);
    // The library lists the new texture after the built-ins, by its file name.
    QListWidget* library = f.window().texture_library()->list();
    QCOMPARE(library->count(), int(builtin_texture_names().size()) + 1);
    QCOMPARE(library->item(library->count() - 1)->data(Qt::UserRole).toString().toStdString(), id);
    QCOMPARE(painter->undo_stack()->count(), 1);
    painter->undo_stack()->undo();
    QCOMPARE(differing_pixels(*f.document().textures().find(id), builtin), std::size_t(0));
    painter->undo_stack()->redo();
    QCOMPARE(differing_pixels(*f.document().textures().find(id), painted), std::size_t(0));
    // Fill and clear.
    painter->clear();
    QCOMPARE(f.document().textures().find(id)->pixel(128, 128)[3], std::uint8_t(0));
    painter->fill();
    QCOMPARE(f.document().textures().find(id)->pixel(3, 3)[3], std::uint8_t(255));
    painter->undo_stack()->undo();
    painter->undo_stack()->undo();
    QCOMPARE(differing_pixels(*f.document().textures().find(id), painted), std::size_t(0));
  }

  // One brush: ] on the model grows the size the painter shows, the circle on the model and on
  // the canvas is that many screen pixels, and a stroke in the painter is that wide on screen.
  void oneBrushSizeInThePainterAndOnTheModel() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.window().show_painter();
    QApplication::processEvents();
    ui::TexturePainter* painter = f.window().painter();
    auto* size = painter->findChild<ui::SliderField*>("BrushSize");
    QVERIFY(size);
    const double before = painter->brush().radius;
    QAction* larger = nullptr;
    for (QAction* a : f.window().findChildren<QAction*>())
      if (a->text() == "Larger Brush") larger = a;
    QVERIFY(larger);
    for (int i = 0; i < 3; ++i)
      larger->trigger();
    const double radius = painter->brush().radius;
    QVERIFY(std::abs(radius - before * 1.2 * 1.2 * 1.2) < 0.01);
    QCOMPARE(std::lround(size->value()), std::lround(radius));
    QCOMPARE(double(f.viewport().brush_circle_radius()), radius);
    // A horizontal stroke across the canvas paints a band 2 × radius screen pixels high.
    painter->new_texture(512);
    painter->brush().hardness = 1.f;
    ui::TextureCanvas* canvas = painter->canvas();
    const QRectF r = canvas->image_rect();
    drag(canvas, r.center() - QPointF(r.width() * 0.3, 0),
         r.center() + QPointF(r.width() * 0.3, 0));
    const std::string id = f.document().highlights().layers[0].texture;
    const Image& t = *f.document().textures().find(id);
    int rows = 0;
    for (int y = 0; y < t.height; ++y)
      rows += t.pixel(t.width / 2, y)[3] > 128;
    const double band_on_screen = rows * r.height() / t.height;
    QVERIFY2(
        std::abs(band_on_screen - 2 * radius) < 0.1 * 2 * radius + 2,
        qPrintable(QString("band %1 screen px, brush radius %2").arg(band_on_screen).arg(radius)));
  }

  void paintingOnTheModelLandsInTheTextureThroughTheProjector() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    f.window().painter()->new_texture(256);  // transparent: nothing shows yet
    QCOMPARE(green_blob(f.grab()).pixels, std::size_t(0));
    const std::string id = f.document().highlights().layers[0].texture;
    f.window().set_tool(ui::Tool::PaintTexture);
    const ProjectorGizmo g = *f.viewport().projector_gizmo();
    const QPointF c = qt(g.center);
    const int undo_before = f.document().undo_stack()->count();
    drag(&f.viewport(), c - QPointF(20, 0), c + QPointF(20, 0));
    QCOMPARE(f.document().undo_stack()->count(), undo_before + 1);
    const Image* texture = f.document().textures().find(id);
    std::size_t painted = 0;
    for (std::size_t i = 3; i < texture->rgba.size(); i += 4)
      painted += texture->rgba[i] > 0;
    QVERIFY2(painted > 200, qPrintable(QString::number(painted)));
    // The stroke shows where it was painted: centred on the cursor's path.
    const Blob stroke = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY2(stroke.pixels > 200, qPrintable(QString::number(stroke.pixels)));
    QVERIFY2(distance(stroke.centroid, c) < 6.0,
             qPrintable(QString("%1,%2").arg(stroke.centroid.x()).arg(stroke.centroid.y())));
    f.document().undo_stack()->undo();
    QCOMPARE(green_blob(f.grab()).pixels, std::size_t(0));
  }

  void aCharactersPartsAreRegionsByName() {
    StudioFixture f;
    QVERIFY(f.open(write_two_sphere_character(dir()), dir() / "knight.glint.json"));
    f.viewport().frame_all();
    f.grab();
    const std::size_t half = f.document().surface().mesh().face_count() / 2;
    // Pick Part on the right sphere: its material becomes the region, by name.
    f.window().set_tool(ui::Tool::PickRegion);
    const QPointF right = qt(f.viewport().to_screen({1.5f, 0.f, 0.6f}));
    drag(&f.viewport(), right, right, Qt::LeftButton, Qt::NoModifier, 1);
    const LayerRegion& picked = f.document().highlights().layers[0].region;
    QCOMPARE(picked.kind, LayerRegion::Kind::Part);
    QCOMPARE(picked.part, std::string("Steel"));
    QCOMPARE(picked.faces.size(), half);
    QCOMPARE(f.viewport().region_faces_shown(), half);
    f.grab();
    const SolvedLayer* on_sword = f.viewport().scene().solved_layer(0);
    QVERIFY(on_sword && on_sword->found && on_sword->maximum.position.x > 0.f);

    // The Region box lists the parts by name; choosing one is an undoable edit.
    auto* parts = f.window().properties_panel()->findChild<QComboBox*>("region_part");
    QVERIFY(parts && parts->isVisibleTo(f.window().properties_panel()));
    QStringList names;
    for (int i = 1; i < parts->count(); ++i)
      names << parts->itemData(i).toString();
    QCOMPARE(names, QStringList({"Skin", "Steel", "HeadMesh", "SwordMesh", "Head", "Sword"}));
    QCOMPARE(parts->currentData().toString(), QString("Steel"));
    const int skin = parts->findData(QString("Skin"));
    parts->setCurrentIndex(skin);
    Q_EMIT parts->activated(skin);
    QCOMPARE(f.document().highlights().layers[0].region.part, std::string("Skin"));
    f.grab();
    const SolvedLayer* on_head = f.viewport().scene().solved_layer(0);
    QVERIFY(on_head && on_head->found && on_head->maximum.position.x < 0.f);
    f.document().undo_stack()->undo();
    QCOMPARE(f.document().highlights().layers[0].region.part, std::string("Steel"));
    f.document().undo_stack()->redo();

    // Saved by name and found again on reopening, faces and all.
    QVERIFY(f.window().save());
    StudioFixture g;
    QVERIFY(g.open(dir() / "knight.glint.json"));
    const LayerRegion& reopened = g.document().highlights().layers[0].region;
    QCOMPARE(reopened.kind, LayerRegion::Kind::Part);
    QCOMPARE(reopened.part, std::string("Skin"));
    QCOMPARE(reopened.faces.size(), half);
    // A mesh file has no named parts: the list is hidden.
    QVERIFY(g.open(write_two_spheres(dir()), dir() / "two.glint.json"));
    QVERIFY(!g.window()
                 .properties_panel()
                 ->findChild<QComboBox*>("region_part")
                 ->isVisibleTo(g.window().properties_panel()));
  }

  // A character plays a clip: the Timeline's Clip box makes the clip's range the shot's, and
  // scrubbing every frame with nothing keyed, the highlight on the Sword's material is drawn on
  // the Sword's pixels as it leaps over the Head — the Sword's faces in the frame's pose, drawn
  // alone (front faces, as the view projects them) into a part mask off screen.
  void aCharactersClipPlaysAndTheHighlightRidesOnItsPart() {
    StudioFixture f;
    QVERIFY(play_the_leap(f));
    auto* clip = f.window().findChild<QComboBox*>("Clip");
    const Timeline& t = f.document().highlights().timeline;
    QCOMPARE(t.first, 1);
    QCOMPARE(t.last, 25);
    const std::vector<std::uint32_t> steel = faces_named(f.document().model().scene, "Steel");
    for (int frame = t.first; frame <= t.last; ++frame) {
      f.document().set_frame(frame);
      const QImage image = f.grab().convertToFormat(QImage::Format_RGB32);
      const double ratio = f.viewport().pixel_ratio();
      const Surface& s = f.document().surface();
      const float top = frame <= 13 ? 0.f : 4.f;
      const float sword_y = s.mesh().positions[s.mesh().triangles[steel[0]].x].y;
      QVERIFY2(frame <= 13 ? sword_y < 1.01f : sword_y > 2.99f,
               qPrintable(QString("frame %1: the Sword is not in the frame's pose").arg(frame)));
      QImage mask(image.size(), QImage::Format_Grayscale8);
      mask.fill(0);
      {
        QPainter painter(&mask);
        painter.setPen(QPen(Qt::white, 2.0));  // a pixel's slack around the part's rim
        painter.setBrush(Qt::white);
        for (const std::uint32_t face : steel) {
          const glm::uvec3 tri = s.mesh().triangles[face];
          if (s.face_normals()[face].z <= 0.f) continue;  // seen from +z
          QPolygonF polygon;
          for (int k = 0; k < 3; ++k) {
            const glm::vec2 p = f.viewport().to_screen(s.mesh().positions[tri[k]]);
            polygon << QPointF(p.x * ratio, p.y * ratio);
          }
          painter.drawPolygon(polygon);
        }
      }
      std::size_t marked = 0, on_part = 0;
      for (int y = 0; y < image.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < image.width(); ++x) {
          const QRgb c = row[x];
          if (!(qGreen(c) > 150 && qRed(c) < 110 && qBlue(c) < 110)) continue;
          ++marked;
          on_part += qGray(mask.pixel(x, y)) > 0;
        }
      }
      QVERIFY2(marked > 30, qPrintable(QString("frame %1: no highlight drawn").arg(frame)));
      QVERIFY2(on_part == marked, qPrintable(QString("frame %1: %2 of %3 highlight pixels off "
                                                     "the Sword (at y = %4)")
                                                 .arg(frame)
                                                 .arg(marked - on_part)
                                                 .arg(marked)
                                                 .arg(top)));
    }
    // Back to the rest pose, and the clip comes back with Undo.
    clip->setCurrentIndex(0);
    Q_EMIT clip->activated(0);
    QVERIFY(f.document().highlights().timeline.clip.empty());
    f.grab();
    QCOMPARE(f.document().surface().mesh().positions, f.document().surface().rest_positions());
    f.document().undo_stack()->undo();
    QCOMPARE(f.document().highlights().timeline.clip, std::string("Leap"));
  }
  // Poses are computed on a thread of their own: a frame whose pose is not ready yet does not
  // hold up the window, and what is on show meanwhile is the last complete frame, pixel for
  // pixel — never the new pose with the old highlights or half a frame.
  void aFrameNotPosedYetLeavesTheLastCompleteFrameOnShow() {
    StudioFixture f;
    QVERIFY(play_the_leap(f));
    const std::uint32_t sword_vertex =
        f.document()
            .surface()
            .mesh()
            .triangles[faces_named(f.document().model().scene, "Steel")[0]]
            .x;
    const auto sword_y = [&] { return f.document().surface().mesh().positions[sword_vertex].y; };
    f.document().set_frame(5);
    const QImage before = f.grab();
    QVERIFY(!f.viewport().scene().stats().pending);
    QVERIFY(sword_y() < 1.01f);
    const Blob shown = green_blob(before, f.viewport().pixel_ratio());
    QVERIFY(shown.pixels > 30);

    BackgroundShot* posing = f.viewport().scene().background();
    QVERIFY(posing);
    posing->set_paused(true);
    f.document().set_frame(20);  // after the leap
    QElapsedTimer clock;
    clock.start();
    bool complete = true;
    const QImage waiting = f.grab_as_is(&complete);
    QVERIFY2(clock.elapsed() < 2000, "the window waited for the pose");
    QVERIFY(!complete);
    QCOMPARE(f.document().frame(), 20);
    QVERIFY2(waiting == before, "the last complete frame stays on show");
    QVERIFY2(sword_y() < 1.01f, "the view's surface keeps the pose on show");
    auto* stage = f.window().findChild<QLabel*>("stage");
    QVERIFY(stage && stage->text().contains("posing frame 20"));

    posing->set_paused(false);
    const QImage after = f.grab();
    QVERIFY(!f.viewport().scene().stats().pending);
    QVERIFY(sword_y() > 2.99f);
    const Blob moved = green_blob(after, f.viewport().pixel_ratio());
    QVERIFY(moved.pixels > 30);
    // The Sword leapt 4 units up: its highlight went up the screen with it.
    QVERIFY2(moved.centroid.y() < shown.centroid.y() - 50,
             qPrintable(QString("%1 → %2").arg(shown.centroid.y()).arg(moved.centroid.y())));
  }

  void layersOnDifferentPartsWithRegions() {
    StudioFixture f;
    QVERIFY(f.open(write_two_spheres(dir()), dir() / "two.glint.json"));
    f.viewport().frame_all();
    ui::LayersPanel* layers = f.window().layers_panel();
    layers->add_layer();
    QCOMPARE(f.document().highlights().layers.size(), std::size_t(2));
    QCOMPARE(f.document().current_layer(), 1);
    f.grab();
    // Pick the right sphere for layer 1 and the left one for layer 0.
    f.window().set_tool(ui::Tool::PickRegion);
    const QPointF left = qt(f.viewport().to_screen({-1.5f, 0.f, 0.6f})),
                  right = qt(f.viewport().to_screen({1.5f, 0.f, 0.6f}));
    drag(&f.viewport(), right, right, Qt::LeftButton, Qt::NoModifier, 1);
    f.document().set_current_layer(0);
    drag(&f.viewport(), left, left, Qt::LeftButton, Qt::NoModifier, 1);
    const auto& ls = f.document().highlights().layers;
    QCOMPARE(ls[0].region.kind, LayerRegion::Kind::Component);
    QCOMPARE(ls[1].region.kind, LayerRegion::Kind::Component);
    QVERIFY(ls[0].region.component != ls[1].region.component);
    // The region tool tints the current layer's part: all faces of one sphere.
    QCOMPARE(f.viewport().region_faces_shown(), f.document().surface().mesh().face_count() / 2);
    f.grab();
    const SolvedLayer* a = f.viewport().scene().solved_layer(0);
    const SolvedLayer* b = f.viewport().scene().solved_layer(1);
    QVERIFY(a && a->found && b && b->found);
    QVERIFY2(a->maximum.position.x < 0.f && b->maximum.position.x > 0.f,
             "maxima not on their parts");

    // Hide, solo and reorder, each undoable (with the Move tool: no region tint).
    f.window().set_tool(ui::Tool::Move);
    QCOMPARE(f.viewport().region_faces_shown(), std::size_t(0));
    f.mark_layer(0);
    f.mark_layer(1);
    const Blob both = green_blob(f.grab());
    layers->list()->item(1)->setCheckState(Qt::Unchecked);
    QVERIFY(!f.document().highlights().layers[1].visible);
    const Blob one = green_blob(f.grab());
    QVERIFY(one.pixels > 50 && one.pixels < both.pixels);
    QVERIFY(one.centroid.x() < qt(f.viewport().to_screen({0.f, 0.f, 0.f})).x());
    f.document().undo_stack()->undo();
    QVERIFY(f.document().highlights().layers[1].visible);
    f.document().set_current_layer(1);
    layers->toggle_solo();
    const Blob solo = green_blob(f.grab());
    QVERIFY(solo.centroid.x() > qt(f.viewport().to_screen({0.f, 0.f, 0.f})).x());
    layers->toggle_solo();
    const std::string first = f.document().highlights().layers[0].name;
    layers->move_layer(-1);
    QCOMPARE(f.document().highlights().layers[1].name, first);
    f.document().undo_stack()->undo();
    QCOMPARE(f.document().highlights().layers[0].name, first);

    // Paint a face region on the left sphere: only its faces, and erasing removes them.
    f.document().set_current_layer(0);
    f.window().set_tool(ui::Tool::PaintRegion);
    drag(&f.viewport(), left - QPointF(10, 0), left + QPointF(10, 0));
    const LayerRegion painted = f.document().highlights().layers[0].region;
    QCOMPARE(painted.kind, LayerRegion::Kind::Faces);
    QVERIFY(painted.faces.size() > 10);
    const auto& component = f.document().surface().topology().face_component;
    const Index left_part = component[painted.faces.front()];
    for (std::uint32_t face : painted.faces)
      QCOMPARE(component[face], left_part);
    drag(&f.viewport(), left - QPointF(10, 0), left + QPointF(10, 0), Qt::LeftButton,
         Qt::ControlModifier);
    QCOMPARE(f.document().highlights().layers[0].region.kind, LayerRegion::Kind::Whole);
  }

  // A keyed shot opened, edited and saved in Studio keeps its timeline, its layer ids and every
  // key; a layer added gets the next free id, not a position.
  void timelineKeysAnOffsetAndScrubsBetweenTheKeys() {
    StudioFixture f;
    QVERIFY(f.open(kBear));
    f.mark_layer(0);
    ui::StudioDocument& doc = f.document();
    ui::TimelinePanel& timeline = *f.window().timeline();
    ui::DopeSheet& sheet = *timeline.dope_sheet();
    QCOMPARE(doc.frame(), 1);
    const Blob at1 = green_blob(f.grab());
    QVERIFY(at1.pixels > 50);
    // Frame 1: I over the viewport keys the layer's placement.
    const std::uint32_t id = doc.shown().layers[0].id;
    const ChannelId u = ChannelId::of_layer(id, LayerChannel::TranslateU);
    const ChannelId v = ChannelId::of_layer(id, LayerChannel::TranslateV);
    // (The widget under the pointer is given: tests share one X display two at a time.)
    const std::vector<ChannelId> keyed = f.window().insert_key(&f.viewport());
    QVERIFY(std::find(keyed.begin(), keyed.end(), u) != keyed.end());
    QVERIFY(std::find(keyed.begin(), keyed.end(), v) != keyed.end());
    // Frame 24 by a click on the ruler; with auto-key on, dragging the highlight keys the move.
    QTest::mouseClick(&sheet, Qt::LeftButton, {}, QPoint(int(std::lround(sheet.x_of(24))), 8));
    QCOMPARE(doc.frame(), 24);
    timeline.auto_key_action()->setChecked(true);
    f.grab();
    const QPointF c = qt(f.viewport().projector_gizmo()->center);
    drag(&f.viewport(), c, c + QPointF(70, 25));
    QCOMPARE(key_frames(doc.highlights(), u), (std::vector<int>{1, 24}));
    QCOMPARE(key_frames(doc.highlights(), v), (std::vector<int>{1, 24}));
    const ProjectorOffsets o24 = doc.shown().layers[0].offsets;
    QVERIFY(std::abs(o24.translate_u) + std::abs(o24.translate_v) > 0.2);
    const Blob at24 = green_blob(f.grab());
    QVERIFY(distance(at24.centroid, at1.centroid) > 40);
    // Frame 12: two smooth keys are flat at both ends, so the offset is the key's value times
    // 3t² − 2t³ with t = 11/23, and the highlight lies that far along its way (a few pixels off
    // a straight line: it moves over the curved belly).
    QTest::mouseClick(&sheet, Qt::LeftButton, {}, QPoint(int(std::lround(sheet.x_of(12))), 8));
    QCOMPARE(doc.frame(), 12);
    const double s = smooth_between(1, 24, 12);
    const ProjectorOffsets o12 = doc.shown().layers[0].offsets;
    QVERIFY(std::abs(o12.translate_u - o24.translate_u * s) < 1e-5);
    QVERIFY(std::abs(o12.translate_v - o24.translate_v * s) < 1e-5);
    const Blob at12 = green_blob(f.grab());
    const QPointF predicted = at1.centroid + (at24.centroid - at1.centroid) * s;
    QVERIFY2(distance(at12.centroid, predicted) < 4,
             qPrintable("frame 12 " + seen_and_predicted(at12.centroid, predicted)));
    // Back on frame 1 by the keyboard's Home: the first picture again.
    timeline.transport_actions()[5]->trigger();
    QCOMPARE(doc.frame(), 1);
    QVERIFY(distance(green_blob(f.grab()).centroid, at1.centroid) < 0.5);
    // Frames already tracked are not solved again when the timeline comes back to them.
    QVERIFY(!f.viewport().scene().stats().searched);
    // The drag's keys were one undo step.
    doc.undo_stack()->undo();
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{1});
    doc.undo_stack()->undo();
    QVERIFY(!doc.highlights().animated());
  }

  void keyedFieldShowsItsStateAndInsertKeyKeysIt() {
    StudioFixture f;
    QVERIFY(f.open(kBear));
    ui::StudioDocument& doc = f.document();
    const std::uint32_t id = doc.shown().layers[0].id;
    const ChannelId u = ChannelId::of_layer(id, LayerChannel::TranslateU);
    doc.insert_keys("Key", {u});
    doc.set_frame(10);
    ui::SliderField* field = f.window().properties_panel()->field("translate_u");
    QVERIFY(field->spin_box()->styleSheet().contains("#5c9a4e"));  // animated
    // Without auto-key, an edit of a keyed channel is a change since the key: shown, orange,
    // the keys untouched.
    const HighlightDocument keyed = doc.highlights();
    field->spin_box()->setValue(0.4);
    QCOMPARE(doc.highlights(), keyed);
    QCOMPARE(doc.shown().layers[0].offsets.translate_u, 0.4f);
    QVERIFY(doc.changed_since_key(u));
    QVERIFY(field->spin_box()->styleSheet().contains("#d9822b"));
    // I over the field keys it there (yellow); undo takes the key away again.
    QCOMPARE(f.window().insert_key(field->slider()), std::vector<ChannelId>{u});
    QCOMPARE(key_frames(doc.highlights(), u), (std::vector<int>{1, 10}));
    QVERIFY(!doc.changed_since_key(u));
    QVERIFY(field->spin_box()->styleSheet().contains("#c9b33a"));
    doc.undo_stack()->undo();
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{1});
    QCOMPARE(doc.shown().layers[0].offsets.translate_u, 0.f);
    // Undo first drops a change since the key (it is no undo step of its own).
    field->spin_box()->setValue(0.3);
    QVERIFY(doc.changed_since_key(u));
    const int index = doc.undo_stack()->index();
    f.window().undo_action()->trigger();
    QVERIFY(!doc.changed_since_key(u));
    QCOMPARE(doc.undo_stack()->index(), index);
    QCOMPARE(doc.shown().layers[0].offsets.translate_u, 0.f);
    // A change since the key lasts until the frame changes.
    field->spin_box()->setValue(0.3);
    QVERIFY(doc.changed_since_key(u));
    doc.set_frame(11);
    QVERIFY(!doc.changed_since_key(u));
    QCOMPARE(doc.shown().layers[0].offsets.translate_u, 0.f);
    QCOMPARE(doc.undo_stack()->index(), 1);  // changes since the key are not undo steps
    // The dope sheet moves, copies and deletes keys, each one undo step.
    ui::DopeSheet& sheet = *f.window().timeline()->dope_sheet();
    sheet.set_selection({{u, 1}});
    const int y = sheet.row_top(2) + ui::DopeSheet::kRowHeight / 2;  // the layer's row
    drag(&sheet, QPointF(sheet.x_of(1), y), QPointF(sheet.x_of(30), y));
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{30});
    sheet.copy_selected();
    doc.set_frame(40);
    sheet.paste();
    QCOMPARE(key_frames(doc.highlights(), u), (std::vector<int>{30, 40}));
    sheet.set_selected_interpolation(Interpolation::Constant);
    QCOMPARE(key_interpolation(doc.highlights(), {u, 40}), Interpolation::Constant);
    sheet.delete_selected();
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{30});
    doc.undo_stack()->undo();
    doc.undo_stack()->undo();
    doc.undo_stack()->undo();
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{30});
    doc.undo_stack()->undo();
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{1});
    // ↓ in a field steps the field, not the timeline (elsewhere it jumps to the previous key,
    // frame 1 here).
    f.window().show();
    QDoubleSpinBox* intensity = f.window().properties_panel()->field("intensity")->spin_box();
    intensity->setFocus();
    const int frame = doc.frame();
    const double value = intensity->value();
    QVERIFY(frame > 1);
    QTest::keyClick(intensity, Qt::Key_Down);
    QCOMPARE(doc.frame(), frame);
    QVERIFY(intensity->value() < value);
  }

  // Run in a child process by autosaveRestoresAfterAKilledProcess: edits, waits for the autosave,
  // then waits to be killed.
  void autosaveChildEditsAndWaits() {
    const QByteArray model = qgetenv("GLINT_TEST_AUTOSAVE_MODEL");
    if (model.isEmpty()) QSKIP("run by autosaveRestoresAfterAKilledProcess");
    StudioFixture f;
    QVERIFY(f.open(std::filesystem::path(model.toStdString())));
    f.document().edit_layer(0, "Tweak", [](HighlightLayer& l) {
      l.name = "Recovered";
      l.offsets.translate_u = 0.37f;
    });
    f.window().layers_panel()->add_layer();
    f.window().painter()->new_texture(64);
    f.window().painter()->fill();
    // A texture imported from outside the document's folder, on the first layer.
    f.document().set_current_layer(0);
    QVERIFY(
        f.window().texture_library()->import_file(qEnvironmentVariable("GLINT_TEST_AUTOSAVE_PNG")));
    const std::filesystem::path record = f.window().autosave().folder() / "record.json";
    QTRY_VERIFY_WITH_TIMEOUT(std::filesystem::exists(record), 20000);
    // Everything above is in the record once the texture is: the fill came last.
    const auto textures_saved = [&] {
      try {
        return ui::read_recovery(record.parent_path()).textures.size();
      } catch (const std::exception& e) {
        std::printf("unreadable record: %s\n", e.what());
        return std::size_t(0);
      }
    };
    QTRY_COMPARE_WITH_TIMEOUT(textures_saved(), std::size_t(2), 40000);
    std::printf("autosaved\n");
    std::fflush(stdout);
    QTest::qWait(600000);  // until killed
  }

  void autosaveRestoresAfterAKilledProcess() {
    const std::filesystem::path folder = dir() / "autosave";
    std::filesystem::create_directories(folder);
    const std::filesystem::path model = folder / "bear.off";
    std::filesystem::copy_file(kBear, model, std::filesystem::copy_options::overwrite_existing);
    const std::filesystem::path recovery = dir() / "recovery";
    qputenv("GLINT_RECOVERY_DIR", QByteArray::fromStdString(recovery.string()));
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("GLINT_TEST_AUTOSAVE_MODEL", QString::fromStdString(model.string()));
    env.insert("GLINT_RECOVERY_DIR", QString::fromStdString(recovery.string()));
    const std::filesystem::path elsewhere = dir() / "elsewhere" / "spot.png";
    std::filesystem::create_directories(elsewhere.parent_path());
    write_png(make_image(24, 16, 200, 30, 30, 255), elsewhere);
    env.insert("GLINT_TEST_AUTOSAVE_PNG", QString::fromStdString(elsewhere.string()));
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::SeparateChannels);
    // The child's own home folder is made below its working folder; killed, it cannot remove it.
    child.setWorkingDirectory(QString::fromStdString(dir().string()));
    child.start(QCoreApplication::applicationFilePath(), {"autosaveChildEditsAndWaits"});
    QVERIFY(child.waitForStarted(20000));
    QByteArray out;
    QElapsedTimer clock;
    clock.start();
    while (!out.contains("autosaved") && clock.elapsed() < 120000
           && child.state() != QProcess::NotRunning) {
      child.waitForReadyRead(1000);
      out += child.readAllStandardOutput();
    }
    QVERIFY2(out.contains("autosaved"), out.constData());
    child.kill();  // SIGKILL: no clean exit, no chance to tidy up
    QVERIFY(child.waitForFinished(20000));

    const std::vector<ui::RecoveryRecord> found = ui::orphaned_recoveries();
    QCOMPARE(found.size(), std::size_t(1));
    QCOMPARE(found[0].model, model);
    QCOMPARE(found[0].sidecar, sidecar_path_for(model));
    {
      StudioFixture f;
      QSignalSpy ready(&f.window(), &ui::MainWindow::document_ready);
      QVERIFY(f.window().restore_recovery(found[0]));
      QVERIFY(ready.wait(60000));
      const HighlightDocument& d = f.document().highlights();
      QCOMPARE(d.layers.size(), std::size_t(2));
      QCOMPARE(d.layers[0].name, std::string("Recovered"));
      QCOMPARE(d.layers[0].offsets.translate_u, 0.37f);
      QVERIFY(f.document().textures().unsaved(d.layers[1].texture));
      const Image* painted = f.document().textures().find(d.layers[1].texture);
      QVERIFY(painted && painted->width == 64);
      // The imported file outside the folder comes back under its own id, pixels and all.
      QVERIFY(d.layers[0].texture.find("spot.png") != std::string::npos);
      const Image* imported = f.document().textures().find(d.layers[0].texture);
      QVERIFY(imported && imported->width == 24 && imported->height == 16);
      QVERIFY(f.document().modified());
      QCOMPARE(f.document().sidecar_path(), sidecar_path_for(model));
      QVERIFY(!std::filesystem::exists(found[0].folder));  // taken over by this Studio
      QVERIFY(ui::orphaned_recoveries(f.window().autosave().folder()).empty());
      // Undo shows the document on disk (here: none yet, the starter layer); redo brings it back.
      f.document().undo_stack()->undo();
      QCOMPARE(f.document().highlights().layers.size(), std::size_t(1));
      f.document().undo_stack()->redo();
      QCOMPARE(f.document().highlights().layers[0].name, std::string("Recovered"));
      // This Studio autosaves it again; saving removes its record.
      QVERIFY(f.window().autosave().save_now());
      QVERIFY(std::filesystem::exists(f.window().autosave().folder() / "record.json"));
      QVERIFY(f.window().save());
      QVERIFY(!std::filesystem::exists(f.window().autosave().folder()));
      QVERIFY(load_sidecar(sidecar_path_for(model)).layers[0].name == "Recovered");
      // Another edit, then a clean exit: nothing left to recover.
      f.document().edit_layer(0, "Tweak", [](HighlightLayer& l) { l.intensity = 0.5f; });
      QVERIFY(f.window().autosave().save_now());
      QVERIFY(std::filesystem::exists(f.window().autosave().folder()));
      f.window().autosave().discard();
    }
    QVERIFY(ui::orphaned_recoveries().empty());
    qunsetenv("GLINT_RECOVERY_DIR");
  }

  void pinnedHighlightStaysOnTheSurfaceAndItsKeysMoveIt() {
    const std::filesystem::path folder = dir() / "pinned";
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(kBear, folder / "bear.off",
                               std::filesystem::copy_options::overwrite_existing);
    StudioFixture f;
    QVERIFY(f.open(folder / "bear.off"));
    f.mark_layer(0);
    ui::StudioDocument& doc = f.document();
    const Blob start = green_blob(f.grab());
    QVERIFY(start.pixels > 50);
    // Following the light, a new light moves the highlight; pinned, it stays.
    const auto light = [&](const glm::vec3& l) {
      doc.edit("Light", [&](HighlightDocument& d) { d.light = Light::directional(l); });
      return green_blob(f.grab());
    };
    const glm::vec3 before = doc.shown().light.vector;
    const Blob followed = light({-0.5f, 0.3f, 1.f});
    QVERIFY(distance(followed.centroid, start.centroid) > 10);
    light(before);
    auto* mode = f.window().properties_panel()->findChild<QComboBox*>("anchor_mode");
    QVERIFY(mode);
    mode->setCurrentIndex(1);
    Q_EMIT mode->activated(1);
    QCOMPARE(doc.shown().layers[0].anchor_mode, AnchorMode::Surface);
    const Blob pinned = green_blob(f.grab());
    QVERIFY(distance(pinned.centroid, start.centroid) < 1.5);  // pinned where it was
    const Blob stayed = light({-0.5f, 0.3f, 1.f});
    QVERIFY2(distance(stayed.centroid, start.centroid) < 3,
             qPrintable(QString("moved %1 px").arg(distance(stayed.centroid, start.centroid))));
    // Keys of the point: frame 1 by I, frame 20 by a drag with auto-key; frame 10 lies between.
    const ChannelId pin = ChannelId::pin(doc.shown().layers[0].id);
    const std::vector<ChannelId> keyed = f.window().insert_key(&f.viewport());
    QVERIFY(std::find(keyed.begin(), keyed.end(), pin) != keyed.end());
    doc.set_frame(20);
    f.window().timeline()->auto_key_action()->setChecked(true);
    f.grab();
    const QPointF c = qt(f.viewport().projector_gizmo()->center);
    drag(&f.viewport(), c, c + QPointF(-60, 40));
    QCOMPARE(key_frames(doc.highlights(), pin), (std::vector<int>{1, 20}));
    const Blob at20 = green_blob(f.grab());
    QVERIFY(distance(at20.centroid, stayed.centroid) > 40);
    doc.set_frame(10);
    const Blob at10 = green_blob(f.grab());
    const double s = smooth_between(1, 20, 10);  // smooth keys ease
    const QPointF predicted = stayed.centroid + (at20.centroid - stayed.centroid) * s;
    QVERIFY2(distance(at10.centroid, predicted) < 6,
             qPrintable("frame 10 " + seen_and_predicted(at10.centroid, predicted)));
    // Saved and read back with its mode and keys.
    QVERIFY(f.window().save_as(folder / "pinned.glint.json"));
    const HighlightDocument saved = load_sidecar(folder / "pinned.glint.json");
    QCOMPARE(saved.layers[0].anchor_mode, AnchorMode::Surface);
    QCOMPARE(saved.layers[0].keys.pin.size(), std::size_t(2));
  }

  // Esc during a drag cancels it: the highlight, the camera, a keyed value go back to where the
  // press found them, and nothing is left on the undo stack.
  void escapeCancelsADragAndRestoresItsStart() {
    StudioFixture f;
    QVERIFY(f.open(kBear));
    ui::StudioDocument& doc = f.document();
    ui::StudioViewport& view = f.viewport();
    f.grab();
    const auto mouse = [&](QEvent::Type type, QPointF p, Qt::MouseButtons buttons) {
      QMouseEvent e(type, p, view.mapToGlobal(p), Qt::LeftButton, buttons, Qt::NoModifier);
      QApplication::sendEvent(&view, &e);
    };
    const auto escape = [&] {
      QKeyEvent override(QEvent::ShortcutOverride, Qt::Key_Escape, Qt::NoModifier);
      QApplication::sendEvent(&view, &override);
      QVERIFY(override.isAccepted());  // the view's, not a window shortcut's
      QTest::keyClick(&view, Qt::Key_Escape);
    };
    const auto half_drag = [&](QPointF from, QPointF by) {
      mouse(QEvent::MouseButtonPress, from, Qt::LeftButton);
      for (int i = 1; i <= 6; ++i)
        mouse(QEvent::MouseMove, from + by * (i / 6.0), Qt::LeftButton);
      f.grab();
    };
    // A highlight drag.
    const HighlightDocument before = doc.highlights();
    const int steps = doc.undo_stack()->count();
    const QPointF c = qt(view.projector_gizmo()->center);
    half_drag(c, QPointF(60, 20));
    QVERIFY(view.interacting());
    QVERIFY(doc.shown().layers[0].offsets.translate_u != before.layers[0].offsets.translate_u);
    escape();
    QVERIFY(!view.interacting());
    mouse(QEvent::MouseButtonRelease, c + QPointF(60, 20), Qt::NoButton);
    QCOMPARE(doc.highlights().layers[0].offsets, before.layers[0].offsets);
    QCOMPARE(doc.undo_stack()->count(), steps);
    QVERIFY(!doc.undo_stack()->canRedo());
    // An orbit.
    const CameraState camera = camera_state(view.camera());
    half_drag(QPointF(30, 30), QPointF(80, 40));
    QVERIFY(!(camera_state(view.camera()) == camera));
    escape();
    mouse(QEvent::MouseButtonRelease, QPointF(110, 70), Qt::NoButton);
    QVERIFY(camera_state(view.camera()) == camera);
    // With auto-key on a keyed channel: the key the drag made goes again.
    const ChannelId u = ChannelId::of_layer(doc.shown().layers[0].id, LayerChannel::TranslateU);
    doc.insert_keys("Key", {u});
    doc.set_frame(30);
    f.window().timeline()->auto_key_action()->setChecked(true);
    const HighlightDocument keyed = doc.highlights();
    f.grab();
    half_drag(qt(view.projector_gizmo()->center), QPointF(-50, 0));
    QCOMPARE(key_frames(doc.highlights(), u), (std::vector<int>{1, 30}));
    escape();
    QCOMPARE(doc.highlights(), keyed);
    QCOMPARE(key_frames(doc.highlights(), u), std::vector<int>{1});
  }

  // Camera keys move the view with the frame, along the orbit between them.
  void cameraKeysMoveTheViewWithTheFrame() {
    StudioFixture f;
    QVERIFY(f.open(kBear));
    ui::StudioDocument& doc = f.document();
    ui::StudioViewport& view = f.viewport();
    const CameraState a = camera_state(view.camera());
    doc.insert_camera_key(a);
    doc.set_frame(21);
    orbit_camera(view.camera(), 60, 0, {0.f, 1.f, 0.f});
    view.camera_moved();
    doc.insert_camera_key(camera_state(view.camera()));
    QCOMPARE(key_frames(doc.highlights(), ChannelId::camera()), (std::vector<int>{1, 21}));
    // Two smooth keys: halfway along the 60° orbit on frame 11 (3t² − 2t³ = ½ at t = ½).
    doc.set_frame(11);
    const CameraState mid = camera_state(view.camera());
    const glm::vec3 from = glm::normalize(a.position - a.focal_point);
    const glm::vec3 now = glm::normalize(mid.position - mid.focal_point);
    const double degrees =
        std::acos(std::clamp(double(glm::dot(from, now)), -1.0, 1.0)) * 180 / M_PI;
    QVERIFY2(std::abs(degrees - 30) < 0.5, qPrintable(QString("%1°").arg(degrees)));
    QVERIFY(std::abs(glm::length(mid.position - mid.focal_point)
                     - glm::length(a.position - a.focal_point))
            < 1e-4f * glm::length(a.position - a.focal_point));
    doc.set_frame(1);
    QVERIFY(glm::length(camera_state(view.camera()).position - a.position)
            < 1e-4f * glm::length(a.position - a.focal_point));
  }

  // A change since the key is drawn at once (the light moves the highlight, not only the
  // shading), and a pin keyed between two pin keys keys the point shown there.
  void changesSinceTheKeyAreDrawnAndPinsKeyWhatIsShown() {
    StudioFixture f;
    QVERIFY(f.open(kBear));
    f.mark_layer(0);
    ui::StudioDocument& doc = f.document();
    doc.edit_keys("Keys", [](HighlightDocument& d) {
      d.light_keys = {{1, {0.4, 0.6, 1.0}}, {40, {0.2, 0.5, 1.0}}};
    });
    doc.set_frame(20);
    const Blob keyed = green_blob(f.grab());
    QVERIFY(keyed.pixels > 50);
    const HighlightDocument before = doc.highlights();
    doc.edit("Light", [](HighlightDocument& d) {
      d.light = Light::directional({-0.5f, 0.3f, 1.f});
    });
    QVERIFY(doc.changed_since_key(ChannelId::light()));
    QCOMPARE(doc.highlights(), before);
    const Blob changed = green_blob(f.grab());
    QVERIFY2(distance(changed.centroid, keyed.centroid) > 10,
             qPrintable(QString("moved %1 px").arg(distance(changed.centroid, keyed.centroid))));
    doc.set_frame(21);
    doc.set_frame(20);
    QVERIFY(distance(green_blob(f.grab()).centroid, keyed.centroid) < 0.5);  // dropped

    // Pinned, keyed at two points: frame 11 shows the point between them, and I keys that point.
    const std::uint32_t id = doc.shown().layers[0].id;
    doc.edit_keys("Pins", [&](HighlightDocument& d) {
      HighlightLayer& l = d.layers[0];
      l.anchor_mode = AnchorMode::Surface;
      l.anchor = SurfacePoint{100, 0.3f, 0.3f};
      l.keys.pin = {{1, SurfacePoint{100, 0.3f, 0.3f}}, {21, SurfacePoint{900, 0.3f, 0.3f}}};
    });
    doc.set_frame(11);
    const std::optional<SurfacePoint> between = doc.shown().layers[0].anchor;
    QVERIFY(between && !(*between == SurfacePoint{100, 0.3f, 0.3f}));
    QVERIFY(!doc.shown().layers[0].pin_segment.has_value());
    const Blob shown = green_blob(f.grab());
    doc.insert_keys("Key", {ChannelId::pin(id)});
    QCOMPARE(key_frames(doc.highlights(), ChannelId::pin(id)), (std::vector<int>{1, 11, 21}));
    QVERIFY(doc.highlights().layers[0].keys.pin[1].value == *between);
    QVERIFY(distance(green_blob(f.grab()).centroid, shown.centroid) < 1.0);
  }

  void keyedShotKeepsItsKeysThroughAnEditAndASave() {
    const std::filesystem::path folder = dir() / "keyed";
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(kBear, folder / "bear.off",
                               std::filesystem::copy_options::overwrite_existing);
    const std::filesystem::path sidecar = folder / "bear-turntable.glint.json";
    std::filesystem::copy_file(
        std::filesystem::path(GLINT_EXAMPLES_DIR) / "bear-turntable.glint.json", sidecar,
        std::filesystem::copy_options::overwrite_existing);
    const HighlightDocument original = load_sidecar(sidecar);
    QVERIFY(original.animated());
    {
      StudioFixture f;
      QVERIFY2(f.open(sidecar), qPrintable(f.error_text.value_or("")));
      f.window().layers_panel()->add_layer();
      f.document().edit_layer(0, "Tweak", [](HighlightLayer& l) { l.intensity = 0.7f; });
      QVERIFY(f.window().save());
    }
    const HighlightDocument saved = load_sidecar(sidecar);
    QCOMPARE(saved.timeline, original.timeline);
    QVERIFY(saved.light_keys == original.light_keys);
    QCOMPARE(saved.layers.size(), std::size_t(3));
    for (std::size_t i = 0; i < 2; ++i) {
      QCOMPARE(saved.layers[i].id, original.layers[i].id);
      QVERIFY(saved.layers[i].keys == original.layers[i].keys);
    }
    QCOMPARE(saved.layers[0].intensity, 0.7f);
    QCOMPARE(saved.layers[2].id, std::uint32_t(3));
    QVERIFY(saved.layers[2].keys.empty());
  }

  void saveQuitReopenFindsEverything() {
    const std::filesystem::path folder = dir() / "roundtrip";
    std::filesystem::create_directories(folder);
    const std::filesystem::path model = folder / "bear.off";
    std::filesystem::copy_file(kBear, model, std::filesystem::copy_options::overwrite_existing);
    HighlightDocument saved;
    Image painted;
    {
      StudioFixture f;
      QVERIFY(f.open(model));
      f.window().layers_panel()->add_layer();
      drag(&f.viewport(), qt(f.viewport().projector_gizmo()->center),
           qt(f.viewport().projector_gizmo()->center) + QPointF(15, 10));
      f.window().painter()->new_texture(128);
      f.window().painter()->fill();
      f.document().edit_layer(1, "Tweak", [](HighlightLayer& l) {
        l.offsets.rotation = 0.3f;
        l.region.kind = LayerRegion::Kind::Faces;
        l.region.faces = {1, 2, 3, 50};
      });
      QVERIFY(f.document().modified());
      QVERIFY(f.window().isWindowModified());
      QVERIFY(f.window().save());
      QVERIFY(!f.document().modified());
      QVERIFY(!f.window().isWindowModified());
      saved = f.document().highlights();
      painted = *f.document().textures().find(saved.layers[1].texture);
      QVERIFY(std::filesystem::exists(folder / saved.layers[1].texture));
      QCOMPARE(saved.layers[1].texture.rfind("bear.textures/", 0), std::size_t(0));
    }
    StudioFixture g;
    QVERIFY2(g.open(sidecar_path_for(model)), qPrintable(g.error_text.value_or("")));
    QCOMPARE(g.document().model().path, model);
    QVERIFY(g.document().highlights().layers == saved.layers);
    // Directions are normalised again on reading: equal to float rounding.
    QVERIFY(glm::length(g.document().highlights().light.vector - saved.light.vector) < 1e-6f);
    QCOMPARE(differing_pixels(*g.document().textures().find(saved.layers[1].texture), painted),
             std::size_t(0));
    QVERIFY(!g.document().modified());
  }

  void lightGizmoDragMovesTheLight() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    const Blob before = green_blob(f.grab(), f.viewport().pixel_ratio());
    const glm::vec3 light_before = f.document().highlights().light.vector;
    const ui::LightGizmo& g = f.viewport().light_gizmo();
    const QPointF c = qt(g.center);
    // To the left edge of the disc: light from the viewer's left, grazing.
    drag(&f.viewport(), c, c + QPointF(-0.8 * g.radius, 0.0));
    const glm::vec3 l = f.document().highlights().light.vector;
    QVERIFY(glm::length(l - light_before) > 0.3f);
    // Screen x maps to the camera's right axis (the front view looks along −z: right is +x).
    QVERIFY2(std::abs(l.x + 0.8f) < 0.01f, qPrintable(QString::number(l.x)));
    QVERIFY(std::abs(l.y) < 0.01f);
    QCOMPARE(f.document().undo_stack()->count(), 1);
    // The highlight follows the light: towards the left.
    const Blob after = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY(after.pixels > 0);
    QVERIFY(after.centroid.x() < before.centroid.x() - 10);
    f.document().undo_stack()->undo();
    QVERIFY(glm::length(f.document().highlights().light.vector - light_before) < 1e-6f);
  }

  void viewportSurvivesReparentingAndResizing() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.mark_layer(0);
    const Blob before = green_blob(f.grab(), f.viewport().pixel_ratio());
    // Floating the view in a window of its own destroys its OpenGL context; VTK must let go of
    // its resources and build them again in the new one.
    QWidget* home = f.viewport().parentWidget();
    auto* stack = qobject_cast<QStackedWidget*>(home);
    QVERIFY(stack);
    QWidget floating;
    floating.resize(800, 600);
    auto* layout = new QVBoxLayout(&floating);
    layout->addWidget(&f.viewport());
    floating.show();
    QVERIFY(QTest::qWaitForWindowExposed(&floating));
    const Blob floated = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY2(floated.pixels > 50, "nothing drawn after re-parenting");
    stack->insertWidget(0, &f.viewport());
    stack->setCurrentIndex(0);
    QApplication::processEvents();
    const Blob back = green_blob(f.grab(), f.viewport().pixel_ratio());
    QVERIFY(back.pixels > 50);
    f.window().resize(1000, 700);
    QApplication::processEvents();
    const QImage small = f.grab();
    QCOMPARE(small.size(), f.viewport().size() * f.viewport().pixel_ratio());
    QVERIFY(green_blob(small).pixels > 20);
    QVERIFY(before.pixels > 50);
  }

  void droppingAFileOpensIt() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    const std::filesystem::path spheres = write_two_spheres(dir());
    auto* mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(QString::fromStdString(spheres.string()))});
    QDragEnterEvent enter(QPoint(500, 400), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&f.window(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(500, 400), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&f.window(), &drop);
    f.window().loader().wait(60000);
    QApplication::processEvents();
    QCOMPARE(f.document().model().path, spheres);
    delete mime;
  }

  void cancellingALoadKeepsTheDocument() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    const HighlightDocument kept = f.document().highlights();
    // A mesh large enough that its curvature takes a while.
    TriangleMesh big = make_icosphere(7, 1.0);
    const std::filesystem::path file = dir() / "big_sphere.off";
    save_mesh_off(big, file);
    bool cancelled = false;
    QObject::connect(&f.window().loader(), &ui::MeshLoader::cancelled, [&] { cancelled = true; });
    f.window().open(file);
    QVERIFY(f.window().loader().busy());
    f.window().loader().cancel();
    QVERIFY(cancelled);
    QTest::qWait(200);
    QCOMPARE(f.document().model().path, kBear);
    QVERIFY(f.document().highlights() == kept);
    QVERIFY(!f.error_title.has_value());
  }

  void commandLineHelpErrorsAndScreenshot() {
    const auto run = [](const QStringList& args, bool display, QString* out = nullptr,
                        QString* err = nullptr) {
      QProcess p;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      if (!display) {
        env.remove("DISPLAY");
        env.remove("WAYLAND_DISPLAY");
        env.remove("QT_QPA_PLATFORM");
      }
      p.setProcessEnvironment(env);
      p.start(GLINT_STUDIO, args);
      p.waitForFinished(120000);
      if (out) *out = QString::fromUtf8(p.readAllStandardOutput());
      if (err) *err = QString::fromUtf8(p.readAllStandardError());
      return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    };
    QString out, err;
    QCOMPARE(run({"--help"}, false, &out), 0);
    QVERIFY2(out.contains("--screenshot") && out.contains("--sidecar"), qPrintable(out));
    QCOMPARE(run({}, false, nullptr, &err), 2);
    QVERIFY2(err.contains("xvfb-run"), qPrintable(err));
    const QString bad = QString::fromStdString((kBadData / "nan.off").string());
    QVERIFY(run({bad, "--screenshot", QString::fromStdString((dir() / "never.png").string())}, true,
                nullptr, &err)
            != 0);
    QVERIFY2(err.contains("nan.off"), qPrintable(err));
    QVERIFY(!std::filesystem::exists(dir() / "never.png"));
    const std::filesystem::path shot = dir() / "shot.png";
    QCOMPARE(run({QString::fromStdString(kBear.string()), "--sidecar",
                  QString::fromStdString((dir() / "cli.glint.json").string()), "--size", "800x600",
                  "--screenshot", QString::fromStdString(shot.string())},
                 true),
             0);
    const QImage image(QString::fromStdString(shot.string()));
    QVERIFY(image.width() >= 800 && image.height() >= 600);
  }

  void compareViewMeasuresCoverage() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.window().set_compare(true);
    QApplication::processEvents();
    f.window().compare_view()->measure();
    const auto& m = f.window().compare_view()->last();
    QVERIFY(m.has_value());
    QVERIFY(m->projected_pixels > 50 && m->halfway_pixels > 50);
    const double expected =
        double(m->both_pixels) / double(m->projected_pixels + m->halfway_pixels - m->both_pixels);
    QCOMPARE(m->iou, expected);
    QVERIFY(f.window().status_text().contains(QString("IoU %1").arg(m->iou, 0, 'f', 3)));
    // The halfway method's highlight grows as its threshold drops; so does its mask.
    const std::size_t halfway = m->halfway_pixels;
    f.document().edit_layer(0, "Threshold", [](HighlightLayer& l) { l.threshold = 0.85f; });
    f.window().compare_view()->measure();
    QVERIFY(f.window().compare_view()->last()->halfway_pixels > halfway);
  }

  // The compare view measures the frame on show: on the leaping character after the leap
  // (frame 20, the Sword at y = 4) the projected mask lies on the Sword where the pane draws it,
  // not where the rest pose has it; until both panes have the frame, measuring waits.
  void comparingACharacterMeasuresTheFrameOnShow() {
    StudioFixture f;
    QVERIFY(play_the_leap(f));
    f.document().set_frame(20);
    f.grab();
    f.window().set_compare(true);
    ui::CompareView* compare = f.window().compare_view();
    QElapsedTimer clock;
    clock.start();
    do {
      QApplication::processEvents(QEventLoop::AllEvents, 20);
      compare->measure();
    } while (!compare->last() && clock.elapsed() < 30000);
    QVERIFY2(compare->last(), "the panes never showed the frame");
    const Image& mask = compare->last()->projected;
    const ui::StudioViewport& pane = *compare->projected();
    QCOMPARE(mask.width, pane.width());
    const Surface& s = f.document().surface();
    const std::vector<std::uint32_t> steel = faces_named(f.document().model().scene, "Steel");
    QVERIFY(s.mesh().positions[s.mesh().triangles[steel[0]].x].y > 2.99f);
    QImage sword(mask.width, mask.height, QImage::Format_Grayscale8);
    sword.fill(0);
    {
      QPainter painter(&sword);
      painter.setPen(QPen(Qt::white, 2.0));  // a pixel's slack around the part's rim
      painter.setBrush(Qt::white);
      for (const std::uint32_t face : steel) {
        if (s.face_normals()[face].z <= 0.f) continue;  // seen from +z
        const glm::uvec3 tri = s.mesh().triangles[face];
        QPolygonF polygon;
        for (int k = 0; k < 3; ++k) {
          const glm::vec2 p = pane.to_screen(s.mesh().positions[tri[k]]);
          polygon << QPointF(p.x, p.y);
        }
        painter.drawPolygon(polygon);
      }
    }
    std::size_t covered = 0, on_sword = 0;
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x) {
        if (mask.pixel(x, y)[0] <= 127) continue;
        ++covered;
        on_sword += qGray(sword.pixel(x, y)) > 0;
      }
    QVERIFY2(covered > 30, qPrintable(QString("projected mask pixels: %1").arg(covered)));
    QVERIFY2(
        on_sword == covered,
        qPrintable(
            QString("%1 of %2 mask pixels off the Sword").arg(covered - on_sword).arg(covered)));
  }

  // The compare view's halfway-vector pane honours the layer's region: with a region of the
  // faces left of the bear's middle, its highlight covers only the part of the whole-model
  // highlight that lies there (it lit the body outside a head region).
  void compareHalfwayPaneHonoursTheRegion() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    f.document().edit_layer(0, "Threshold", [](HighlightLayer& l) { l.threshold = 0.8f; });
    f.window().set_compare(true);
    QApplication::processEvents();
    f.window().compare_view()->measure();
    const std::size_t whole = f.window().compare_view()->last()->halfway_pixels;
    QVERIFY(whole > 500);
    const TriangleMesh& m = f.document().surface().mesh();
    const BoundingBox box = bounding_box(m);
    const float middle = 0.5f * (box.min.x + box.max.x);
    f.document().edit_layer(0, "Paint Region", [&](HighlightLayer& l) {
      l.region.kind = LayerRegion::Kind::Faces;
      l.region.faces.clear();
      for (std::uint32_t face = 0; face < m.face_count(); ++face) {
        const glm::uvec3 t = m.triangles[face];
        if (m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x < 3.f * middle)
          l.region.faces.push_back(face);
      }
    });
    f.window().compare_view()->measure();
    const std::size_t left = f.window().compare_view()->last()->halfway_pixels;
    QVERIFY2(left > 50, "the region's part of the highlight is gone");
    QVERIFY2(left < whole * 3 / 4,
             qPrintable(QString("region %1 of whole %2").arg(left).arg(whole)));
    f.document().undo_stack()->undo();
    f.window().compare_view()->measure();
    QCOMPARE(f.window().compare_view()->last()->halfway_pixels, whole);
  }

  // Not a check: writes the screenshots in docs/images when GLINT_DOC_SCREENSHOTS names a folder
  // (scripts/make-screenshots.sh), by doing what an artist would do.
  // Wheel zoom in and out over the model, in three units, then a document opened inside the
  // running session after a model of other units: the whole model stays in view throughout.
  void zoomAndReopenKeepTheModelInView() {
    StudioFixture f;
    for (const auto& [scale, offset] :
         {std::pair{1.f, glm::vec3(0.f)}, std::pair{100.f, glm::vec3(0.f)},
          std::pair{1000.f, glm::vec3(40000.f, -25000.f, 9000.f)}}) {
      const std::filesystem::path model =
          write_placed_bear(dir() / ("zoom-" + std::to_string(int(scale)) + ".off"), scale, offset);
      QVERIFY(f.open(model, dir() / ("zoom-" + std::to_string(int(scale)) + ".glint.json")));
      const std::size_t framed = model_pixels(f.grab());
      QVERIFY2(framed > 2000, qPrintable(QString("model pixels %1").arg(framed)));
      const QPointF centre(f.viewport().width() / 2.0, f.viewport().height() / 2.0);
      std::size_t previous = framed;
      for (int notch = 0; notch < 3; ++notch) {
        wheel(&f.viewport(), centre, 1);
        const std::size_t now = model_pixels(f.grab());
        // Zooming in makes the model larger on screen, never cut away.
        QVERIFY2(now > previous, qPrintable(QString("notch %1 at ×%2: %3 model pixels after %4")
                                                .arg(notch + 1)
                                                .arg(double(scale))
                                                .arg(now)
                                                .arg(previous)));
        previous = now;
      }
      for (int notch = 0; notch < 3; ++notch)
        wheel(&f.viewport(), centre, -1);
      const std::size_t back = model_pixels(f.grab());
      QVERIFY2(std::abs(double(back) - double(framed)) < 0.02 * double(framed),
               qPrintable(QString("×%1: %2 model pixels back out, %3 framed")
                              .arg(double(scale))
                              .arg(back)
                              .arg(framed)));
      QVERIFY(f.window().save());
    }
    // Ctrl+O of the unit bear's document while the millimetre bear far away is open.
    QVERIFY(f.open(dir() / "zoom-1.glint.json"));
    const std::size_t reopened = model_pixels(f.grab());
    QVERIFY2(reopened > 2000, qPrintable(QString("model pixels %1").arg(reopened)));
  }

  // A copy of the bear alone in a new, empty folder below the test folder.
  std::filesystem::path bear_in_fresh_folder(const std::string& name) const {
    const std::filesystem::path folder = dir() / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(kBear, folder / "bear.off");
    return folder / "bear.off";
  }

  // Every save writes every file the sidecar names: a textures folder deleted under a running
  // session is written again whole, not with only the texture just painted.
  void saveAfterTheTexturesFolderVanishedWritesEveryTexture() {
    const std::filesystem::path model = bear_in_fresh_folder("vanished");
    const std::filesystem::path folder = model.parent_path();
    StudioFixture f;
    QVERIFY(f.open(model));
    f.window().layers_panel()->add_layer();
    f.document().set_current_layer(0);
    f.window().painter()->new_texture(64);
    f.window().painter()->fill();
    f.document().set_current_layer(1);
    f.window().painter()->new_texture(64);
    f.window().painter()->fill();
    QVERIFY(f.window().save());
    const HighlightDocument first = f.document().highlights();
    QVERIFY(first.layers[0].texture != first.layers[1].texture);
    const Image kept = *f.document().textures().find(first.layers[0].texture);
    std::filesystem::remove_all(folder / "bear.textures");
    // One stroke on the second layer's texture, then Save.
    f.window().show_painter();
    QApplication::processEvents();
    ui::TextureCanvas* canvas = f.window().painter()->canvas();
    f.window().painter()->brush().color = {0.1f, 0.9f, 0.1f};
    const QRectF r = canvas->image_rect();
    drag(canvas, r.center(), r.center() + QPointF(r.width() * 0.2, 0));
    QVERIFY(f.document().modified());
    QVERIFY(f.window().save());
    QVERIFY(!f.document().modified());
    const HighlightDocument saved = load_sidecar(sidecar_path_for(model));
    for (const HighlightLayer& l : saved.layers)
      QVERIFY2(std::filesystem::exists(folder / l.texture), l.texture.c_str());
    QCOMPARE(differing_pixels(read_png(folder / saved.layers[0].texture), kept), std::size_t(0));
    QCOMPARE(differing_pixels(read_png(folder / saved.layers[1].texture),
                              *f.document().textures().find(saved.layers[1].texture)),
             std::size_t(0));
  }

  // A save that fails (here the sidecar's name is taken by a folder) shows the error, keeps the
  // unsaved document and leaves the previous set as it was, with no new texture beside it.
  void aFailedSaveKeepsTheDocumentAndThePreviousSet() {
    const std::filesystem::path model = bear_in_fresh_folder("failed-save");
    const std::filesystem::path folder = model.parent_path();
    StudioFixture f;
    QVERIFY(f.open(model));
    QVERIFY(f.window().save());
    const std::string before = [&] {
      std::ifstream in(sidecar_path_for(model));
      return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    f.window().painter()->new_texture(64);
    f.window().painter()->fill();
    const std::filesystem::path taken = folder / "taken.glint.json";
    std::filesystem::create_directories(taken);
    QVERIFY(!f.window().save_as(taken));
    QVERIFY(f.error_text && f.error_text->contains("taken.glint.json"));
    QVERIFY(f.error_text->contains("folder"));
    QVERIFY(f.document().modified());
    QVERIFY(f.window().isWindowModified());
    QVERIFY(!std::filesystem::exists(folder / "bear.textures"));
    std::ifstream in(sidecar_path_for(model));
    QCOMPARE(std::string(std::istreambuf_iterator<char>(in), {}), before);
    // The document is intact: the next Save writes it.
    f.error_text.reset();
    QVERIFY(f.window().save());
    QVERIFY(std::filesystem::exists(folder / f.document().highlights().layers[0].texture));
  }

  // Every file a saved sidecar names lies below its folder: the model (a save elsewhere is
  // refused, the document kept) and textures (an imported PNG from elsewhere is copied in, the
  // original never written).
  void savedFilesStayBelowTheDocument() {
    const std::filesystem::path folder = dir() / "below";
    const std::filesystem::path elsewhere = dir() / "elsewhere";
    std::filesystem::create_directories(folder);
    std::filesystem::create_directories(elsewhere);
    const std::filesystem::path model = folder / "bear.off";
    std::filesystem::copy_file(kBear, model, std::filesystem::copy_options::overwrite_existing);
    const std::filesystem::path png = elsewhere / "dot.png";
    write_png(make_builtin_texture("disc"), png);
    const auto png_time = std::filesystem::last_write_time(png);
    StudioFixture f;
    QVERIFY(f.open(model));
    QVERIFY(f.window().texture_library()->import_file(QString::fromStdString(png.string())));
    const std::string imported = f.document().highlights().layers[0].texture;
    QVERIFY2(imported.rfind("..", 0) == 0, imported.c_str());
    // Saved where the model is not below: refused with a message, nothing written.
    QVERIFY(!f.window().save_as(elsewhere / "bear.glint.json"));
    QVERIFY(f.error_text && f.error_text->contains("relative path"));
    QVERIFY(!std::filesystem::exists(elsewhere / "bear.glint.json"));
    QVERIFY(f.document().modified());
    // Saved beside the model: the texture is copied below the document.
    f.error_text.reset();
    QVERIFY(f.window().save());
    const HighlightDocument saved = load_sidecar(sidecar_path_for(model));
    QCOMPARE(saved.model_file, std::string("bear.off"));
    const std::string copied = saved.layers[0].texture;
    QVERIFY2(copied.rfind("bear.textures/", 0) == 0, copied.c_str());
    QVERIFY(std::filesystem::exists(folder / copied));
    QCOMPARE(differing_pixels(read_png(folder / copied), read_png(png)), std::size_t(0));
    QVERIFY(std::filesystem::last_write_time(png) == png_time);
    StudioFixture g;
    QVERIFY2(g.open(sidecar_path_for(model)), qPrintable(g.error_text.value_or("")));
    QCOMPARE(g.document().highlights().layers[0].texture, copied);
  }

  // The same document, light and camera give the same picture whatever happened before: a
  // layer picked onto the right sphere and widened to the whole model stays there through an
  // orbit and back, through F, and through save and reopen.
  void sameDocumentLightAndCameraGiveTheSamePicture() {
    const std::filesystem::path folder = dir() / "history";
    std::filesystem::create_directories(folder);
    const std::filesystem::path model = write_two_spheres(folder);
    Blob before;
    {
      StudioFixture f;
      QVERIFY(f.open(model));
      f.viewport().frame_all();
      f.grab();
      f.window().set_tool(ui::Tool::PickRegion);
      const QPointF right = qt(f.viewport().to_screen({1.5f, 0.f, 0.6f}));
      drag(&f.viewport(), right, right, Qt::LeftButton, Qt::NoModifier, 1);
      f.window().set_tool(ui::Tool::Move);
      f.document().edit_layer(0, "Whole Model", [](HighlightLayer& l) { l.region = {}; });
      QVERIFY(f.document().highlights().layers[0].anchor.has_value());
      f.mark_layer(0);
      const QImage start = f.grab();
      before = green_blob(start, f.viewport().pixel_ratio());
      QVERIFY(before.pixels > 50);
      QVERIFY(before.centroid.x() > qt(f.viewport().to_screen({0.f, 0.f, 0.f})).x());
      const QPointF c(f.viewport().width() / 2.0, f.viewport().height() / 2.0);
      drag(&f.viewport(), c, c + QPointF(30, 0), Qt::MiddleButton);
      f.grab();
      drag(&f.viewport(), c + QPointF(30, 0), c, Qt::MiddleButton);
      QCOMPARE(changed_pixels(f.grab(), start, 0), std::size_t(0));
      f.viewport().frame_all();
      const QImage framed = f.grab();
      f.viewport().frame_all();
      QCOMPARE(changed_pixels(f.grab(), framed, 0), std::size_t(0));
      QVERIFY(f.window().save());
    }
    StudioFixture g;
    QVERIFY2(g.open(sidecar_path_for(model)), qPrintable(g.error_text.value_or("")));
    const Blob after = green_blob(g.grab(), g.viewport().pixel_ratio());
    QVERIFY(after.pixels > 50);
    QVERIFY2(
        distance(after.centroid, before.centroid) < 2.0,
        qPrintable(
            QString("centroid moved by %1 px").arg(distance(after.centroid, before.centroid))));
  }

  // A layer whose region holds no lit point says so in the layer list and the status bar, and
  // stays selectable; it recovers when the light reaches its region.
  // Compare view: each pane frames the whole model on entering it and on F; the single view's
  // framing, twice as wide as a pane, cut the model at the panes' sides.
  void comparePanesFrameTheModel() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    // Model pixels (warm, as model_pixels() counts them) in the outermost columns.
    auto touches_the_sides = [](const QImage& frame) {
      for (int y = 0; y < frame.height(); ++y)
        for (const int x : {0, 1, frame.width() - 2, frame.width() - 1}) {
          const QRgb c = frame.pixel(x, y);
          if (qRed(c) > qBlue(c) + 12) return true;
        }
      return false;
    };
    f.viewport().frame_all();
    // Zoomed in the single view so that the model fills its width.
    for (int notch = 0; notch < 2; ++notch)
      wheel(&f.viewport(), QPointF(f.viewport().width() / 2.0, f.viewport().height() / 2.0), 1);
    f.window().set_compare(true);
    for (int i = 0; i < 5; ++i)
      QApplication::processEvents();
    ui::StudioViewport* pane = f.window().compare_view()->projected();
    QImage frame = pane->grabFramebuffer();
    QVERIFY2(!touches_the_sides(frame), "the model is cut at the pane's sides after entering");
    QVERIFY(model_pixels(frame) > 2000);
    wheel(pane, QPointF(pane->width() / 2.0, pane->height() / 2.0), 8);
    QVERIFY(touches_the_sides(pane->grabFramebuffer()));
    for (QAction* a : f.window().findChildren<QAction*>())
      if (a->shortcut() == QKeySequence(Qt::Key_F)) a->trigger();
    QApplication::processEvents();
    QVERIFY2(!touches_the_sides(pane->grabFramebuffer()), "F did not frame the pane");
  }

  // The gizmo and the texture show the same projector: after the light moves, after an orbit and
  // after offsets, the texture's footprint lies inside the gizmo's rectangle and fills much of
  // it (a rounded square fills most of its projector).
  void gizmoAndTextureShowTheSameProjector() {
    StudioFixture f;
    QVERIFY(f.open(std::filesystem::path(GLINT_MODELS_DIR) / "cgal/cow.off"));
    f.document().edit_layer(0, "Square",
                            [](HighlightLayer& l) { l.texture = "builtin:rounded-square"; });
    f.mark_layer(0);
    auto check = [&](const char* step) {
      // The gizmo as this frame drew it: read before any further event (a late layout or a
      // solve finishing) can move it after the frame was grabbed.
      QApplication::processEvents();
      const QImage frame = f.viewport().grabFramebuffer().convertToFormat(QImage::Format_RGB32);
      const auto gizmo = f.viewport().projector_gizmo();
      QVERIFY2(gizmo && gizmo->valid, step);
      const double ratio = f.viewport().pixel_ratio();
      // Distance outside the quad (≤ 0 inside), in logical pixels, whatever its winding.
      const auto& q = gizmo->corners;
      auto cross = [](glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; };
      const float winding = cross(q[1] - q[0], q[2] - q[1]) > 0.f ? 1.f : -1.f;
      auto outside = [&](glm::vec2 p) {
        float worst = -1e9f;
        for (int k = 0; k < 4; ++k) {
          const glm::vec2 a = q[k], b = q[(k + 1) % 4];
          worst = std::max(worst, -winding * cross(b - a, p - a) / glm::length(b - a));
        }
        return worst;
      };
      std::size_t inside = 0, total = 0;
      for (int y = 0; y < frame.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
        for (int x = 0; x < frame.width(); ++x) {
          const QRgb c = row[x];
          if (!(qGreen(c) > 150 && qRed(c) < 110 && qBlue(c) < 110)) continue;
          ++total;
          const glm::vec2 p(float((x + 0.5) / ratio), float((y + 0.5) / ratio));
          inside += outside(p) <= 2.f;
        }
      }
      const glm::vec2 d1 = gizmo->corners[1] - gizmo->corners[0];
      const glm::vec2 d2 = gizmo->corners[3] - gizmo->corners[0];
      const double area = std::abs(double(d1.x * d2.y - d1.y * d2.x)) * ratio * ratio;
      QVERIFY2(double(total) > 0.25 * area,
               qPrintable(
                   QString("%1: %2 texture pixels, gizmo %3 px²").arg(step).arg(total).arg(area)));
      QVERIFY2(double(inside) >= 0.98 * double(total),
               qPrintable(QString("%1: %2 of %3 texture pixels outside the gizmo")
                              .arg(step)
                              .arg(total - inside)
                              .arg(total)));
    };
    check("opened");
    f.document().edit("Light", [](HighlightDocument& d) {
      d.light = Light::directional({-0.6f, 0.5f, 0.8f});
    });
    check("light moved");
    const QPointF c(f.viewport().width() / 2.0, f.viewport().height() / 2.0);
    drag(&f.viewport(), c, c + QPointF(40, 15), Qt::MiddleButton);
    check("orbited");
    f.document().edit_layer(0, "Offsets", [](HighlightLayer& l) {
      l.offsets.translate_u = 0.3f;
      l.offsets.translate_v = -0.2f;
      l.offsets.rotation = 0.6f;
      l.offsets.scale_u = 1.4f;
      l.offsets.scale_v = 0.8f;
    });
    check("offsets");
    drag(&f.viewport(), c + QPointF(40, 15), c + QPointF(-30, 0), Qt::MiddleButton);
    check("offsets, orbited");
  }

  // The Textures panel shows the current layer's texture, in every document.
  void texturesPanelFollowsTheCurrentLayer() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    QListWidget* list = f.window().texture_library()->list();
    auto selected = [&] {
      return list->currentItem() ? list->currentItem()->data(Qt::UserRole).toString() : QString();
    };
    QCOMPARE(selected(), QString::fromStdString(f.document().highlights().layers[0].texture));
    f.document().edit_layer(0, "Cross", [](HighlightLayer& l) { l.texture = "builtin:cross"; });
    QCOMPARE(selected(), QString("builtin:cross"));
    QVERIFY(f.open(std::filesystem::path(GLINT_MODELS_DIR) / "cgal/cow.off",
                   dir() / "cow-textures.glint.json"));
    QCOMPARE(selected(), QString::fromStdString(f.document().highlights().layers[0].texture));
    QVERIFY(selected() != "builtin:cross");
  }

  // The Open dialog lists every format Glint reads, in either case; the progress text is never
  // clipped.
  void openDialogListsEveryFormatAndProgressFits() {
    const QString filters = ui::MainWindow::open_filters();
    for (const std::string& ext : mesh_file_extensions()) {
      const QString e = QString::fromStdString(ext);
      QVERIFY2(filters.contains("*" + e + " ") || filters.contains("*" + e + ")"), qPrintable(e));
      QVERIFY2(filters.contains("*" + e.toUpper()), qPrintable(e));
    }
    QVERIFY(filters.contains("*.glint.json"));
    StudioFixture f;
    QVERIFY(open_bear(f));
    QProgressBar* bar = f.window().progress_bar();
    Q_EMIT f.window().loader().progress("Reading the highlight document", 1.0);
    QVERIFY(bar->minimumWidth()
            >= bar->fontMetrics().horizontalAdvance("Reading the highlight document  100%"));
  }

  // Opening a document never grows the window: 1440 × 900 stays 1440 × 900 (it grew to 972
  // while the properties showed both method groups for a moment), and so does --screenshot.
  void openingADocumentKeepsTheWindowSize() {
    StudioFixture f;
    QCOMPARE(f.window().size(), QSize(1440, 900));
    QVERIFY(open_bear(f));
    QCOMPARE(f.window().size(), QSize(1440, 900));
    f.document().edit_layer(0, "Halfway",
                            [](HighlightLayer& l) { l.method = HighlightMethod::HalfwayVector; });
    QApplication::processEvents();
    QCOMPARE(f.window().size(), QSize(1440, 900));
    const QString shot = QString::fromStdString((dir() / "shot.png").string());
    QProcess studio;
    studio.start(GLINT_STUDIO, {"--screenshot", shot, QString::fromStdString(kBear.string())});
    QVERIFY(studio.waitForFinished(120000));
    QCOMPARE(studio.exitCode(), 0);
    QCOMPARE(QImage(shot).size(), QSize(1440, 900));
  }

  // The outline in the viewport is as wide as its setting, and stays so through F.
  void outlineWidthFollowsTheSettingThroughFrameAll() {
    StudioFixture f;
    QVERIFY(open_bear(f));
    // The median run of outline pixels where each row first meets the model from the left or
    // the right: the line's width across a near-vertical stretch of silhouette.
    auto width_on_screen = [&](float width) {
      SilhouetteStyle style;
      style.color = {1.f, 0.f, 0.f};
      style.width = width;
      f.viewport().scene().set_silhouettes(style);
      const QImage image = f.grab().convertToFormat(QImage::Format_RGB32);
      auto red = [&](int x, int y) {
        const QRgb c = image.pixel(x, y);
        return qRed(c) > 200 && qGreen(c) < 50 && qBlue(c) < 50;
      };
      std::vector<int> runs;
      for (int y = 0; y < image.height(); ++y)
        for (const int step : {1, -1}) {
          int x = step > 0 ? 0 : image.width() - 1;
          while (x >= 0 && x < image.width() && !red(x, y))
            x += step;
          int run = 0;
          for (; x >= 0 && x < image.width() && red(x, y); x += step)
            ++run;
          if (run > 0) runs.push_back(run);
        }
      if (runs.size() < 50) return 0.0;
      std::nth_element(runs.begin(), runs.begin() + runs.size() / 2, runs.end());
      return double(runs[runs.size() / 2]);
    };
    QCOMPARE(width_on_screen(1.f), 1.0);
    QCOMPARE(width_on_screen(2.f), 2.0);
    QCOMPARE(width_on_screen(4.f), 4.0);
    f.viewport().frame_all();
    QCOMPARE(width_on_screen(2.f), 2.0);
  }

  // Values the sidecar reader cannot judge alone are named on open, with their fallback: an
  // unknown built-in texture, a missing PNG, region faces and a part beyond the model's.
  void documentProblemsAreNamedOnOpen() {
    const std::filesystem::path model = bear_in_fresh_folder("problems");
    HighlightDocument d =
        load_sidecar(std::filesystem::path(GLINT_TEST_DATA_DIR) / "sidecar/valid.glint.json");
    d.layers.resize(2);
    for (HighlightLayer& l : d.layers)
      l.method = HighlightMethod::ProjectedTexture;
    d.layers[0].texture = "builtin:no-such-shape";
    d.layers[0].region.kind = LayerRegion::Kind::Faces;
    d.layers[0].region.faces = {1, 2, 27648, 90000};
    d.layers[1].texture = "gone.png";
    d.layers[1].region.kind = LayerRegion::Kind::Component;
    d.layers[1].region.component = 50;
    save_sidecar(d, sidecar_path_for(model));
    StudioFixture f;
    QVERIFY2(f.open(sidecar_path_for(model)), qPrintable(f.error_text.value_or("")));
    QVERIFY(f.window().problems_label()->isVisible());
    QVERIFY2(f.window().problems_label()->text().contains("4 problems"),
             qPrintable(f.window().problems_label()->text()));
    const QString message = f.window().problems_label()->toolTip();
    for (const char* expected :
         {"/layers/0/region/faces: 2 of 4 faces are beyond the model's 27648",
          "/layers/1/region/component: part 51 does not exist", "no built-in texture",
          "gone.png: no such file"})
      QVERIFY2(message.contains(expected), qPrintable(expected + QString("\n") + message));
    QCOMPARE(f.document().highlights().layers.size(), std::size_t(2));  // nothing dropped
    QVERIFY(model_pixels(f.grab()) > 2000);                             // the model still draws
  }

  void layerWithNoLitPointSaysSo() {
    StudioFixture f;
    QVERIFY(f.open(write_two_spheres(dir()), dir() / "unlit.glint.json"));
    const TriangleMesh& mesh = f.document().surface().mesh();
    std::vector<std::uint32_t> back;
    for (std::uint32_t t = 0; t < mesh.face_count(); ++t)
      if (mesh.positions[mesh.triangles[t].x].z < -0.5f) back.push_back(t);
    f.document().edit_layer(0, "Back Region", [&](HighlightLayer& l) {
      l.region.kind = LayerRegion::Kind::Faces;
      l.region.faces = back;
    });
    f.grab();
    QApplication::processEvents();
    ui::LayersPanel* layers = f.window().layers_panel();
    QVERIFY(layers->unlit(0));
    QVERIFY2(layers->list()->item(0)->text().contains("no lit point"),
             qPrintable(layers->list()->item(0)->text()));
    QVERIFY2(f.window().statusBar()->currentMessage().contains("no lit point"),
             qPrintable(f.window().statusBar()->currentMessage()));
    f.document().set_current_layer(0);
    QCOMPARE(layers->list()->currentRow(), 0);
    // Light from behind: the back region is lit and seen from a camera behind too.
    f.document().edit("Light Behind", [](HighlightDocument& d) {
      d.light = Light::directional({0.f, 0.2f, -1.f});
    });
    f.viewport().standard_view(StandardView::Back);
    f.grab();
    QApplication::processEvents();
    QVERIFY(!layers->unlit(0));
    QVERIFY(!layers->list()->item(0)->text().contains("no lit point"));
  }

  // Recent files hold canonical absolute paths, whatever the path the file was opened by.
  void recentFilesAreCanonicalAbsolutePaths() {
    const std::filesystem::path folder =
        QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString();
    std::filesystem::create_directories(folder / "models");
    std::filesystem::copy_file(kBear, folder / "models" / "recent-bear.off",
                               std::filesystem::copy_options::overwrite_existing);
    const QString before = QDir::currentPath();
    QDir::setCurrent(QString::fromStdString((folder / "models").string()));
    {
      StudioFixture f;
      QVERIFY(f.open("../models/./recent-bear.off"));
    }
    QDir::setCurrent(before);
    const QStringList recent = QSettings().value("recent").toStringList();
    QVERIFY(!recent.isEmpty());
    const std::filesystem::path expected =
        std::filesystem::canonical(folder / "models" / "recent-bear.off");
    QCOMPARE(recent.front(), QString::fromStdString(expected.string()));
    std::filesystem::remove_all(folder / "models");
  }

  // Started in the model's folder with a relative path, Save writes the same document as with an
  // absolute path: beside the model, naming it relatively.
  void relativeOpenSavesLikeAbsolute() {
    const std::filesystem::path folder = dir() / "relative";
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(kBear, folder / "bear.off",
                               std::filesystem::copy_options::overwrite_existing);
    const QString before = QDir::currentPath();
    QDir::setCurrent(QString::fromStdString(folder.string()));
    {
      StudioFixture f;
      QVERIFY(f.open("bear.off"));
      f.document().edit_layer(0, "Tint", [](HighlightLayer& l) { l.color = {1.f, 0.5f, 0.5f}; });
      QVERIFY2(f.window().save(), qPrintable(f.error_text.value_or("")));
    }
    QDir::setCurrent(before);
    const HighlightDocument saved = load_sidecar(folder / "bear.off.glint.json");
    QCOMPARE(saved.model_file, std::string("bear.off"));
    StudioFixture g;
    QVERIFY(g.open(folder / "bear.off.glint.json"));
    QCOMPARE(g.document().highlights().layers[0].color, glm::vec3(1.f, 0.5f, 0.5f));
  }

  void documentationScreenshots() {
    const QString out = qEnvironmentVariable("GLINT_DOC_SCREENSHOTS");
    if (out.isEmpty()) QSKIP("set GLINT_DOC_SCREENSHOTS to a folder to write the screenshots");
    ui::use_studio_theme(*qApp);
    StudioFixture f;
    f.window().resize(1440, 900);
    QVERIFY(open_bear(f, "docs.glint.json"));
    // Layer 1: the star on the tummy, turned a little and nudged up.
    f.document().edit_layer(0, "Tummy", [](HighlightLayer& l) {
      l.name = "Tummy star";
      l.offsets.rotation = 0.35f;
      l.offsets.scale_u = l.offsets.scale_v = 1.3f;
    });
    // Layer 2: on the head only, with a texture painted by hand.
    f.window().layers_panel()->add_layer();
    f.grab();
    f.window().set_tool(ui::Tool::PaintRegion);
    const QPointF head = qt(f.viewport().to_screen({0.03f, 0.5f, 0.3f}));
    for (int row = -2; row <= 2; ++row)
      drag(&f.viewport(), head + QPointF(-45, row * 12), head + QPointF(45, row * 12));
    f.grab();
    QVERIFY(f.viewport().grab().save(out + "/studio-region.png"));
    f.window().set_tool(ui::Tool::Move);
    f.document().edit_layer(1, "Head", [](HighlightLayer& l) {
      l.name = "Head sparkle";
      l.color = {1.f, 0.93f, 0.62f};
      l.offsets.scale_u = l.offsets.scale_v = 1.6f;
    });
    ui::TexturePainter* painter = f.window().painter();
    f.window().show_painter();
    QApplication::processEvents();
    painter->new_texture(256);
    painter->brush().radius = 26.f;
    painter->brush().hardness = 0.75f;
    painter->brush().mirror_x = true;
    painter->brush().mirror_y = true;
    ui::TextureCanvas* canvas = painter->canvas();
    const QRectF r = canvas->image_rect();
    const auto at = [&](double u, double v) {
      return r.topLeft() + QPointF(u * r.width(), v * r.height());
    };
    drag(canvas, at(0.5, 0.12), at(0.5, 0.45), Qt::LeftButton, Qt::NoModifier, 30);
    drag(canvas, at(0.12, 0.5), at(0.45, 0.5), Qt::LeftButton, Qt::NoModifier, 30);
    painter->brush().radius = 14.f;
    drag(canvas, at(0.3, 0.3), at(0.42, 0.42), Qt::LeftButton, Qt::NoModifier, 20);
    f.window().set_tool(ui::Tool::Move);
    f.grab();
    QApplication::processEvents();
    QVERIFY(f.window().grab().save(out + "/studio-painter.png"));
    f.window().findChild<QDockWidget*>("PropertiesDock")->raise();
    QApplication::processEvents();
    f.grab();
    QVERIFY(f.window().grab().save(out + "/studio-main.png"));
    f.document().set_current_layer(0);
    f.window().set_compare(true);
    QApplication::processEvents();
    f.window().compare_view()->measure();
    QApplication::processEvents();
    QVERIFY(f.window().grab().save(out + "/studio-compare.png"));
  }
};

int main(int argc, char** argv) {
  // Each test function runs in its own process, two at a time: each gets its own home folder so
  // that their settings (recent files, window state) never mix. Mesa keeps its shader cache.
  const QByteArray home = qgetenv("HOME");
  if (qEnvironmentVariableIsEmpty("MESA_SHADER_CACHE_DIR") && !home.isEmpty())
    qputenv("MESA_SHADER_CACHE_DIR", home + "/.cache/mesa_shader_cache");
  QTemporaryDir own_home(QDir::currentPath() + "/home-XXXXXX");       // not below the temp folder,
  if (own_home.isValid()) qputenv("HOME", own_home.path().toUtf8());  // which recent files skip
  QSurfaceFormat::setDefaultFormat(glint::ui::VtkViewport::surface_format());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName("GlintTest");
  StudioTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_studio.moc"
