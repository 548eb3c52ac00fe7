// Frames: the figure lands where the model's kinematics puts it. Each link's colour is at the
// midpoint of its joints (projected with the frame's camera), each joint marker at its joint,
// the background elsewhere; the ghost, behind the figure, shows its legend's colour and leaves
// the figure's; the same input renders the same pixels.
#include <gtest/gtest.h>

#include "model/kinematics.hpp"
#include "render/figure.hpp"
#include "render/pixels.hpp"
#include "render/renderer.hpp"

namespace biped9 {
namespace {

using test::pixel_at;
using test::rgb_of;

constexpr int kFrameWidth = 1280, kFrameHeight = 720;

// Legs apart (leg 1 forward, leg 2 back), torso leaning a little: no link covers another's
// midpoint.
model::VectorQ pose() {
  model::VectorQ q;
  q << 0.3, 1.05, 0.1, 0.5, -0.4, 0.1, -0.45, -0.5, 0.3;
  return q;
}

const model::Robot& table2() {
  static const model::Robot robot = model::Robot::table2();
  return robot;
}

render::FrameInput input_of(const model::VectorQ& q, std::optional<model::VectorQ> ghost = {},
                            std::optional<model::Vector2> push = {}, bool legend_push = false) {
  render::FrameInput in;
  in.robot = &table2();
  in.point.q = q;
  in.point.push = push;
  in.legend_push = legend_push;
  if (ghost) {
    in.ghost = render::TrajectoryPoint{};
    in.ghost->q = *ghost;
  }
  return in;
}

render::Font& font() {
  static render::Font f(render::Font::default_path());
  return f;
}

// draw_frame's layout and camera for `in`.
render::FrameLayout layout_of(const render::FrameInput& in, int width = kFrameWidth,
                              int height = kFrameHeight) {
  return render::frame_layout(font(), width, height, in);
}
render::Camera camera_of(const render::FrameInput& in) {
  return render::frame_camera(layout_of(in), in);
}

render::Image render_pose(const model::VectorQ& q, std::optional<model::VectorQ> ghost = {},
                          std::optional<model::Vector2> push = {}, bool legend_push = false) {
  render::Renderer renderer(kFrameWidth, kFrameHeight);
  const render::FrameInput in = input_of(q, ghost, push, legend_push);
  render::draw_frame(renderer.painter(), kFrameWidth, kFrameHeight, in);
  render::Image image;
  renderer.render(render::kFrameBackground, image);
  return image;
}

model::Data kinematics(const model::VectorQ& q) {
  model::Data d;
  d.q = q;
  model::forward_kinematics(model::Robot::table2(), d);
  return d;
}

// A standing pose at 1280×720: the hip at the viewport's centre column, the floor at 82 % of
// its height, at the reference scale 720 / 2.2 px/m (the figure fits it).
TEST(Frame, CameraCentresTheHipAtTheReferenceScale) {
  model::VectorQ q = pose();
  q(0) = 2.5;
  const render::FrameInput in = input_of(q);
  const render::FrameLayout layout = layout_of(in);
  const render::Camera cam = camera_of(in);
  EXPECT_DOUBLE_EQ(cam.pixels_per_m, 720 / 2.2);
  EXPECT_DOUBLE_EQ(layout.pixels_per_m, 720 / 2.2);
  const render::Rect& vp = layout.viewport;
  const render::Vec2 floor = cam.to_pixels({2.5, 0});
  EXPECT_FLOAT_EQ(floor.x(), vp.x + 0.5f * vp.width);
  EXPECT_NEAR(floor.y(), vp.y + 0.82 * vp.height, 1e-3);
  const render::Vec2 d = cam.to_pixels({3.5, 1.0}) - floor;
  EXPECT_NEAR(d.x(), 720 / 2.2, 1e-3);
  EXPECT_NEAR(d.y(), -720 / 2.2, 1e-3);  // up in the world is up in the image (row 0 on top)
}

TEST(Frame, LinksAndJointsAreWhereTheModelPutsThem) {
  const model::VectorQ q = pose();
  const render::Image image = render_pose(q);
  const model::Data d = kinematics(q);
  const render::Camera cam = camera_of(input_of(q));

  for (int leg = 0; leg < 2; ++leg) {
    const auto& j = d.leg[leg].r_joint;  // hip, knee, ankle, toe
    for (int k = 0; k < 3; ++k) {
      const model::Vector2 mid = 0.5 * (j[k] + j[k + 1]);
      EXPECT_EQ(pixel_at(image, cam.to_pixels(mid)), rgb_of(render::kLegColors[leg]))
          << "leg " << leg + 1 << " link " << k;
    }
    for (int k = 0; k < 3; ++k)  // hip, knee, ankle markers
      EXPECT_EQ(pixel_at(image, cam.to_pixels(j[k])), rgb_of(render::kJointColor))
          << "leg " << leg + 1 << " joint " << k;
  }
  const model::Robot robot = model::Robot::table2();
  const model::Vector2 torso_mid =
      d.leg[0].r_joint[0] + d.R0v * model::Vector2(0, 0.5 * robot.torso.length);
  EXPECT_EQ(pixel_at(image, cam.to_pixels(torso_mid)), rgb_of(render::kTorsoColor));

  // Clear of the figure: 1.5 m either side of the hip, 0.8 m up (below the legend).
  for (const double dx : {-1.5, 1.5})
    EXPECT_EQ(pixel_at(image, cam.to_pixels({q(0) + dx, 0.8})), rgb_of(render::kFrameBackground));
}

TEST(Frame, GhostShowsItsLegendColourAndLeavesTheFigures) {
  // The ghost 1 m ahead of the main figure: its links in its own colour.
  const model::VectorQ q = pose();
  model::VectorQ ahead = q;
  ahead(0) += 1.0;
  const render::Image image = render_pose(q, ahead);
  const render::Camera cam = camera_of(input_of(q, ahead));
  const model::Data ahead_data = kinematics(ahead);
  const auto& j = ahead_data.leg[0].r_joint;
  const test::Rgb ghost = rgb_of(render::kGhostLinkColor);
  EXPECT_EQ(pixel_at(image, cam.to_pixels(0.5 * (j[0] + j[1]))), ghost);  // thigh
  EXPECT_EQ(pixel_at(image, cam.to_pixels(j[1])), ghost);  // the knee, where two links meet
  // The ghost on the figure itself: every link keeps the figure's colour.
  const render::Image same = render_pose(q, q);
  const model::Data data = kinematics(q);
  const auto& m = data.leg;
  for (int leg = 0; leg < 2; ++leg)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(pixel_at(same, cam.to_pixels(0.5 * (m[leg].r_joint[k] + m[leg].r_joint[k + 1]))),
                rgb_of(render::kLegColors[leg]))
          << "leg " << leg + 1 << " link " << k;
  // The legend's swatches (rows 28 px apart from 40 px: leg 1, leg 2, centre of mass, ghost)
  // in the colours drawn.
  const render::FrameLayout layout = layout_of(input_of(q, ahead));
  const float x = layout.legend_box.x + 15;
  EXPECT_EQ(pixel_at(image, {x, 40}), rgb_of(render::kLegColors[0]));
  EXPECT_EQ(pixel_at(image, {x, 40 + 28}), rgb_of(render::kLegColors[1]));
  EXPECT_EQ(pixel_at(image, {x, 40 + 3 * 28}), ghost);
  // Distinct from every colour of the figure and the ground.
  for (const render::Color c :
       {render::kLegColors[0], render::kLegColors[1], render::kTorsoColor, render::kJointColor,
        render::kGroundFill, render::kGroundLine, render::kFrameBackground, render::kInkColor})
    EXPECT_NE(rgb_of(c), ghost);
}

// A diverged run's state, the hip 1e40 m up and far along: drawn in bounded time (the ground's
// ticks and the CoM's plumb line are counted or cut at the image, not stepped to where float
// steps stall), the camera still on the figure and the ground out of view.
TEST(Frame, FarAwayPoseOfADivergedRunIsFramed) {
  model::VectorQ q = pose();
  q(0) = -4.6e39;
  q(1) = 1.7e40;
  const render::Image image = render_pose(q);
  const render::FrameInput in = input_of(q);
  const render::Camera cam = camera_of(in);
  const render::Rect vp = layout_of(in).viewport;
  const render::Vec2 hip = cam.to_pixels(kinematics(q).leg[0].r_joint[0]);
  EXPECT_TRUE(hip.x() >= vp.x && hip.x() <= vp.right() && hip.y() >= vp.y &&
              hip.y() <= vp.bottom());
  EXPECT_EQ(pixel_at(image, {5, kFrameHeight - 5.0f}), rgb_of(render::kFrameBackground));
}

// A push on the torso's CoM: an arrow of kPushScale per body weight ending at the CoM, in
// the push's colour along its shaft and at its head; none for a zero force or no push column.
TEST(Frame, PushIsAnArrowEndingAtTheTorsosCentreOfMass) {
  const model::VectorQ q = pose();
  const model::Robot robot = model::Robot::table2();
  const model::Vector2 f(120, -40);  // N: forward and down, the arrow comes from behind above
  const model::Vector2 tail = kinematics(q).torso_cm - (render::kPushScale / robot.weight()) * f;
  const render::Camera cam = camera_of(input_of(q, {}, f));
  const test::Rgb push = rgb_of(render::kPushColor), background = rgb_of(render::kFrameBackground);
  const model::Vector2 cm = kinematics(q).torso_cm;
  const std::array<model::Vector2, 3> along = {0.75 * tail + 0.25 * cm, 0.5 * (tail + cm),
                                               0.1 * tail + 0.9 * cm};  // shaft, shaft, head
  const render::Image pushed = render_pose(q, {}, f);
  for (const model::Vector2& p : along) EXPECT_EQ(pixel_at(pushed, cam.to_pixels(p)), push);
  // No push, or a zero one: the background where the shaft was, and the same pixels as none.
  const render::Image none = render_pose(q), zero = render_pose(q, {}, model::Vector2::Zero());
  for (int k = 0; k < 2; ++k) EXPECT_EQ(pixel_at(none, cam.to_pixels(along[k])), background);
  EXPECT_EQ(zero.rgb, none.rgb);
  std::size_t push_pixels = 0;
  for (int y = 0; y < kFrameHeight; ++y)
    for (int x = 0; x < kFrameWidth; ++x) push_pixels += none.at(x, y) == push;
  EXPECT_EQ(push_pixels, 0u);
}

// The leftmost column of the legend's "leg 1" swatch (its colour in the top right corner).
int legend_left(const render::Image& image) {
  const test::Rgb leg1 = rgb_of(render::kLegColors[0]);
  for (int x = kFrameWidth / 2; x < kFrameWidth; ++x)
    for (int y = 0; y < 60; ++y)
      if (image.at(x, y) == leg1) return x;
  return -1;
}

// In an animation with a push, the legend is laid out for the push's entry in every frame:
// while the push acts its row is added below the others, and nothing else in the legend moves.
TEST(Frame, LegendDoesNotMoveWhenAPushStarts) {
  const model::VectorQ q = pose();
  const model::Vector2 f(120, -40);
  const render::Image before = render_pose(q, pose(), model::Vector2::Zero(), true);
  const render::Image during = render_pose(q, pose(), f, true);
  ASSERT_GT(legend_left(before), kFrameWidth / 2);
  EXPECT_EQ(legend_left(during), legend_left(before));
  // The legend's rows above the push's (leg 1, leg 2, centre of mass, ghost: 4 rows of 28 px
  // from 40 px) are the same pixels; the push's row below them differs.
  const int x0 = kFrameWidth - 400, rows_end = 40 + 28 * 3 + 14;
  std::size_t differ_above = 0, differ_push_row = 0;
  for (int x = x0; x < kFrameWidth; ++x) {
    for (int y = 0; y < rows_end; ++y) differ_above += before.at(x, y) != during.at(x, y);
    for (int y = rows_end; y < rows_end + 28; ++y)
      differ_push_row += before.at(x, y) != during.at(x, y);
  }
  EXPECT_EQ(differ_above, 0u);
  EXPECT_GT(differ_push_row, 0u);
  // Laid out for the visible entries only, the legend moves left when the push's (the widest)
  // appears: what the animation's layout avoids.
  EXPECT_LT(legend_left(render_pose(q, pose(), f, false)),
            legend_left(render_pose(q, pose(), model::Vector2::Zero(), false)));
}

TEST(Frame, SameInputSamePixels) {
  EXPECT_EQ(render_pose(pose()).rgb, render_pose(pose()).rgb);
}

}  // namespace
}  // namespace biped9

namespace biped9 {
namespace {

// A stair (0.3 m up at x = 0.5 m) under the pose: the camera's base is the ground's mean height
// over the hip's x ± 1 m; below the upper tread the ground's fill, above the lower tread by
// the riser the background; the profile's line at the riser's foot and top.
TEST(Frame, GroundProfileIsFilledAndTheCameraFollowsIt) {
  const model::Ground stair({model::Vector2(-2, 0), model::Vector2(0.5, 0),
                             model::Vector2(0.5, 0.3), model::Vector2(3, 0.3)});
  const model::VectorQ q = pose();  // hip at x = 0.3
  render::FrameInput in = input_of(q);
  in.ground = &stair;
  const render::Camera cam = camera_of(in);
  const render::Rect vp = layout_of(in).viewport;
  // 0.8 m of the 2 m at 0.3 m: the mean height at 82 % of the viewport.
  EXPECT_NEAR(cam.to_pixels({0, 0.3 * (1.3 - 0.5) / 2.0}).y(), vp.y + 0.82 * vp.height, 1e-3);
  render::Renderer renderer(kFrameWidth, kFrameHeight);
  render::draw_frame(renderer.painter(), kFrameWidth, kFrameHeight, in);
  render::Image image;
  renderer.render(render::kFrameBackground, image);
  // 0.1 m right of the riser, 0.05 m under the upper tread: filled; 0.05 m above the lower
  // tread 0.1 m left of it, the background (the robot's feet are further left, at x < 0.5).
  EXPECT_EQ(pixel_at(image, cam.to_pixels({1.2, 0.25})), rgb_of(render::kGroundFill));
  EXPECT_EQ(pixel_at(image, cam.to_pixels({1.8, 0.25})), rgb_of(render::kGroundFill));
  EXPECT_EQ(pixel_at(image, cam.to_pixels({1.2, 0.35})), rgb_of(render::kFrameBackground));
  EXPECT_EQ(pixel_at(image, cam.to_pixels({-1.3, 0.05})), rgb_of(render::kFrameBackground));
  EXPECT_EQ(pixel_at(image, cam.to_pixels({-1.3, -0.05})), rgb_of(render::kGroundFill));
  // The flat floor's camera is the one without a ground: y = 0 at 82 %.
  EXPECT_NEAR(camera_of(input_of(q)).to_pixels({0, 0}).y(), vp.y + 0.82 * vp.height, 1e-3);
}

}  // namespace
}  // namespace biped9
