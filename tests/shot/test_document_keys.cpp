// document_keys: edits made on one frame written back into the keys (auto-key or a change "since
// the key"), Insert Key, and moving, pasting and retiming keys; values against the tracks.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "glint/shot/document_at_frame.hpp"
#include "glint/shot/document_channels.hpp"
#include "glint/shot/document_keys.hpp"

namespace glint {
namespace {

constexpr double kRadians = std::numbers::pi / 180.0;

// Layer 7 has Offset U keyed 0 → 1 over frames 1–25 (linear); layer 9 has no keys.
HighlightDocument shot() {
  HighlightDocument d;
  d.light = Light::directional({0, 0, 1});
  HighlightLayer a;
  a.id = 7;
  a.name = "Star";
  a.offsets.translate_u = 0.5f;
  a.keys[LayerChannel::TranslateU] = {{1, 0.0, Interpolation::Linear}, {25, 1.0}};
  HighlightLayer b;
  b.id = 9;
  b.name = "Sheen";
  d.layers = {a, b};
  return d;
}

// The still document of `frame` after `change`, written back.
FrameEdit edit_at(const HighlightDocument& keyed, int frame, bool auto_key,
                  void (*change)(HighlightDocument&)) {
  const HighlightDocument shown = document_at_frame(keyed, frame);
  HighlightDocument edited = shown;
  change(edited);
  return apply_frame_edit(keyed, shown, edited, frame, auto_key);
}

TEST(DocumentKeys, AnEditThatChangesNothingGivesTheSameDocument) {
  const HighlightDocument d = shot();
  for (bool auto_key : {false, true}) {
    const FrameEdit e = edit_at(d, 13, auto_key, [](HighlightDocument&) {});
    EXPECT_EQ(e.document, d);
    EXPECT_TRUE(e.unkeyed.empty());
  }
}

TEST(DocumentKeys, AnUnkeyedChannelTakesTheEditAsItsStaticValue) {
  const FrameEdit e =
      edit_at(shot(), 13, false, [](HighlightDocument& d) { d.layers[1].offsets.scale_u = 2.f; });
  EXPECT_FLOAT_EQ(e.document.layers[1].offsets.scale_u, 2.f);
  EXPECT_TRUE(e.document.layers[1].keys.empty());
  EXPECT_TRUE(e.unkeyed.empty());
  // The keyed layer is untouched: its static value, not the one shown on frame 13 (0.5 too).
  EXPECT_EQ(e.document.layers[0], shot().layers[0]);
}

TEST(DocumentKeys, AKeyedChannelChangedWithoutAutoKeyKeepsItsKeysAndIsReported) {
  const FrameEdit e = edit_at(shot(), 7, false,
                              [](HighlightDocument& d) { d.layers[0].offsets.translate_u = 0.9f; });
  EXPECT_EQ(e.document, shot());
  ASSERT_EQ(e.unkeyed.size(), 1u);
  EXPECT_EQ(e.unkeyed[0], ChannelId::of_layer(7, LayerChannel::TranslateU));
}

TEST(DocumentKeys, AutoKeyKeysTheChangedChannelOnTheFrame) {
  // Frame 13 shows 0.5 (halfway, linear); keyed to 0.8 there, frame 7 lies on the new segment
  // 1 → 13 from 0 to 0.8: 0.8 × 6/12 = 0.4.
  const FrameEdit e = edit_at(shot(), 13, true,
                              [](HighlightDocument& d) { d.layers[0].offsets.translate_u = 0.8f; });
  const Track<double>& t = e.document.layers[0].keys[LayerChannel::TranslateU];
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].frame, 13);
  EXPECT_NEAR(t[1].value, 0.8, 1e-7);
  EXPECT_EQ(t[1].interpolation, Interpolation::Linear);  // the key before it
  EXPECT_NEAR(document_at_frame(e.document, 7).layers[0].offsets.translate_u, 0.4, 1e-6);
  EXPECT_NEAR(document_at_frame(e.document, 19).layers[0].offsets.translate_u, 0.9, 1e-6);
  EXPECT_TRUE(e.unkeyed.empty());
}

TEST(DocumentKeys, AutoKeyOnAnUnkeyedChannelMakesItsFirstKey) {
  const FrameEdit e = edit_at(shot(), 40, true, [](HighlightDocument& d) {
    d.layers[1].offsets.rotation = float(30 * kRadians);
    d.light = Light::directional({1, 0, 0});
  });
  const Track<double>& r = e.document.layers[1].keys[LayerChannel::Rotation];
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].frame, 40);
  EXPECT_NEAR(r[0].value, 30.0, 1e-5);  // keys hold degrees
  EXPECT_EQ(r[0].interpolation, Interpolation::Smooth);
  ASSERT_EQ(e.document.light_keys.size(), 1u);
  EXPECT_EQ(e.document.light_keys[0].value, glm::dvec3(1, 0, 0));
  // Only what changed is keyed.
  EXPECT_EQ(e.document.layers[1].keys.count(), 1u);
  EXPECT_EQ(e.document.layers[0].keys.count(), 2u);
}

TEST(DocumentKeys, LayersAreMatchedByIdWhenReorderedAddedOrRemoved) {
  HighlightDocument keyed = shot();
  const FrameEdit swapped =
      edit_at(keyed, 5, false, [](HighlightDocument& d) { std::swap(d.layers[0], d.layers[1]); });
  ASSERT_EQ(swapped.document.layers.size(), 2u);
  EXPECT_EQ(swapped.document.layers[1], keyed.layers[0]);  // the star, keys and all
  EXPECT_EQ(swapped.document.layers[0], keyed.layers[1]);

  const FrameEdit added = edit_at(keyed, 5, true, [](HighlightDocument& d) {
    HighlightLayer l;
    l.id = 12;
    d.layers.push_back(l);
  });
  ASSERT_EQ(added.document.layers.size(), 3u);
  EXPECT_TRUE(added.document.layers[2].keys.empty());
  EXPECT_EQ(added.document.layers[0], keyed.layers[0]);

  const FrameEdit removed =
      edit_at(keyed, 5, true, [](HighlightDocument& d) { d.layers.erase(d.layers.begin()); });
  ASSERT_EQ(removed.document.layers.size(), 1u);
  EXPECT_EQ(removed.document.layers[0].id, 9u);
  EXPECT_TRUE(removed.document.layers[0].keys.empty());
}

TEST(DocumentKeys, InsertKeyReplacesAKeyAndKeepsItsInterpolation) {
  HighlightDocument d = shot();
  HighlightDocument values = document_at_frame(d, 1);
  values.layers[0].offsets.translate_u = -0.25f;
  insert_key(d, ChannelId::of_layer(7, LayerChannel::TranslateU), 1, values);
  const Track<double>& t = d.layers[0].keys[LayerChannel::TranslateU];
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].value, -0.25);
  EXPECT_EQ(t[0].interpolation, Interpolation::Linear);
  // Keys of a layer the values lack are not made up.
  insert_key(d, ChannelId::of_layer(99, LayerChannel::TranslateU), 1, values);
  EXPECT_EQ(d, [&] {
    HighlightDocument e = shot();
    e.layers[0].keys[LayerChannel::TranslateU][0].value = -0.25;
    return e;
  }());
}

TEST(DocumentKeys, MovePasteRemoveAndRetime) {
  HighlightDocument d = shot();
  const ChannelId u = ChannelId::of_layer(7, LayerChannel::TranslateU);
  // Moving the first key onto the second replaces it.
  const std::vector<KeyRef> moved = move_keys(d, std::vector<KeyRef>{{u, 1}}, 24);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].frame, 25);
  ASSERT_EQ(key_frames(d, u), std::vector<int>{25});
  EXPECT_DOUBLE_EQ(d.layers[0].keys[LayerChannel::TranslateU][0].value, 0.0);

  // Both keys pasted ten frames later; the originals stay.
  HighlightDocument p = shot();
  const std::vector<KeyRef> both{{u, 1}, {u, 25}};
  const std::vector<KeyRef> pasted = paste_keys(p, shot(), both, 10);
  EXPECT_EQ(pasted.size(), 2u);
  EXPECT_EQ(key_frames(p, u), (std::vector<int>{1, 11, 25, 35}));
  // Between two keys of 1.0 (a plateau): 1.0, no overshoot.
  EXPECT_NEAR(document_at_frame(p, 30).layers[0].offsets.translate_u, 1.0, 1e-9);
  // Between the pasted 11 (0.0, linear) and the original 25 (1.0): linear, 0.5 at 18.
  EXPECT_NEAR(document_at_frame(p, 18).layers[0].offsets.translate_u, 0.5, 1e-6);

  set_interpolation(p, both, Interpolation::Constant);
  EXPECT_EQ(key_interpolation(p, {u, 1}), Interpolation::Constant);
  EXPECT_EQ(key_interpolation(p, {u, 11}), Interpolation::Linear);
  EXPECT_FALSE(key_interpolation(p, {u, 2}).has_value());
  EXPECT_TRUE(remove_key(p, {u, 11}));
  EXPECT_FALSE(remove_key(p, {u, 11}));
  EXPECT_EQ(key_frames(p, u), (std::vector<int>{1, 25, 35}));
  EXPECT_DOUBLE_EQ(document_at_frame(p, 20).layers[0].offsets.translate_u, 0.0);  // constant
}

TEST(DocumentKeys, ASurfacePointIsKeyedLikeAnyChannel) {
  HighlightDocument d = shot();
  d.layers[1].anchor_mode = AnchorMode::Surface;
  d.layers[1].anchor = SurfacePoint{3, 0.2f, 0.2f};
  const ChannelId pin = ChannelId::pin(9);
  EXPECT_EQ(layer_channel_ids(d.layers[1]).back(), pin);
  EXPECT_EQ(channel_label(d, pin), "Sheen · Surface point");
  // Moved with auto-key on frame 20: a key there; without, a static move.
  const FrameEdit keyed = edit_at(d, 20, true, [](HighlightDocument& e) {
    e.layers[1].anchor = SurfacePoint{8, 0.5f, 0.25f};
  });
  ASSERT_EQ(keyed.document.layers[1].keys.pin.size(), 1u);
  EXPECT_EQ(keyed.document.layers[1].keys.pin[0].frame, 20);
  EXPECT_EQ(keyed.document.layers[1].keys.pin[0].value, (SurfacePoint{8, 0.5f, 0.25f}));
  const FrameEdit moved = edit_at(d, 20, false, [](HighlightDocument& e) {
    e.layers[1].anchor = SurfacePoint{8, 0.5f, 0.25f};
  });
  EXPECT_TRUE(moved.document.layers[1].keys.pin.empty());
  EXPECT_EQ(moved.document.layers[1].anchor, (SurfacePoint{8, 0.5f, 0.25f}));
  // Between two pin keys the still document carries the way between them; it never goes back
  // into the keyed document.
  HighlightDocument two = keyed.document;
  two.layers[1].keys.pin.push_back({30, SurfacePoint{9, 0.f, 0.f}, Interpolation::Linear});
  const FrameEdit still =
      edit_at(two, 25, false, [](HighlightDocument& e) { e.layers[1].intensity = 0.5f; });
  EXPECT_FALSE(still.document.layers[1].pin_segment.has_value());
  EXPECT_EQ(still.document.layers[1].keys.pin, two.layers[1].keys.pin);
  // Back to following the maximum: the pin keys go.
  const FrameEdit back = edit_at(
      two, 25, false, [](HighlightDocument& e) { e.layers[1].anchor_mode = AnchorMode::Maximum; });
  EXPECT_TRUE(back.document.layers[1].keys.pin.empty());
}

TEST(DocumentKeys, ChannelsAndLabels) {
  const HighlightDocument d = shot();
  const std::vector<ChannelId> all = all_channels(d);
  EXPECT_EQ(all.size(), 2 + 2 * (kLayerChannelCount + 3));
  EXPECT_EQ(all[0], ChannelId::light());
  EXPECT_EQ(channel_label(d, ChannelId::of_layer(7, LayerChannel::TranslateU)), "Star · Offset U");
  EXPECT_EQ(channel_label(d, ChannelId::color(9)), "Sheen · Colour");
  EXPECT_TRUE(has_keys(d, ChannelId::of_layer(7, LayerChannel::TranslateU)));
  EXPECT_FALSE(has_keys(d, ChannelId::of_layer(7, LayerChannel::TranslateV)));
  EXPECT_FALSE(has_keys(d, ChannelId::of_layer(3, LayerChannel::TranslateU)));
}

}  // namespace
}  // namespace glint
