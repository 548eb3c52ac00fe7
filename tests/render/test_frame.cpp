// Frames: the figure lands where the model's kinematics puts it. Each link's colour is at the
// midpoint of its joints (projected with the frame's camera), each joint marker at its joint,
// the background elsewhere; a translucent ghost blends each pixel once, even where its links
// overlap; the same input renders the same pixels.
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

render::Image render_pose(const model::VectorQ& q, std::optional<model::VectorQ> ghost = {},
                          std::optional<model::Vector2> push = {}, bool legend_push = false) {
  const model::Robot robot = model::Robot::table2();
  render::Renderer renderer(kFrameWidth, kFrameHeight);
  render::FrameInput in;
  in.robot = &robot;
  in.point.q = q;
  in.point.push = push;
  in.legend_push = legend_push;
  if (ghost) {
    in.ghost = render::TrajectoryPoint{};
    in.ghost->q = *ghost;
  }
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

TEST(Frame, CameraFollowsTheHipAtAFixedScale) {
  const render::Camera cam = render::follow_camera(kFrameWidth, kFrameHeight, 2.5);
  EXPECT_EQ(cam.to_pixels({2.5, 0}), render::Vec2(640, static_cast<float>(0.82 * 720)));
  const render::Vec2 d = cam.to_pixels({3.5, 1.0}) - cam.to_pixels({2.5, 0});
  EXPECT_FLOAT_EQ(d.x(), 720 / 2.2);
  EXPECT_FLOAT_EQ(d.y(), -720 / 2.2);  // up in the world is up in the image (row 0 on top)
}

TEST(Frame, LinksAndJointsAreWhereTheModelPutsThem) {
  const model::VectorQ q = pose();
  const render::Image image = render_pose(q);
  const model::Data d = kinematics(q);
  const render::Camera cam = render::follow_camera(kFrameWidth, kFrameHeight, q(0));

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

TEST(Frame, GhostIsTranslucentAndCoversEachPixelOnce) {
  // The ghost alone over the background: its pose 1 m ahead of the main figure.
  const model::VectorQ q = pose();
  model::VectorQ ghost = q;
  ghost(0) += 1.0;
  const render::Image image = render_pose(q, ghost);
  const model::Data d = kinematics(ghost);
  const render::Camera cam = render::follow_camera(kFrameWidth, kFrameHeight, q(0));

  const std::array<double, 3> once = test::blend(render::kGhostColor, render::kFrameBackground);
  const auto& j = d.leg[0].r_joint;
  const test::Rgb thigh = pixel_at(image, cam.to_pixels(0.5 * (j[0] + j[1])));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(thigh[c], once[c], 1.0) << "channel " << c;
  // The knee, where thigh and shank overlap, and the hip, where five links meet: the same.
  EXPECT_EQ(pixel_at(image, cam.to_pixels(j[1])), thigh);
  EXPECT_EQ(pixel_at(image, cam.to_pixels(j[0])), thigh);
}

// A diverged run's state, the hip 1e40 m up and far along: drawn in bounded time (the ground's
// ticks and the CoM's plumb line are counted, not stepped to where float steps stall), with no
// figure and no plumb line in the sky above the ground.
TEST(Frame, FarAwayPoseOfADivergedRunDrawsOnlyTheGround) {
  model::VectorQ q = pose();
  q(0) = -4.6e39;
  q(1) = 1.7e40;
  const render::Image image = render_pose(q);
  const float ground =
      static_cast<float>(render::follow_camera(kFrameWidth, kFrameHeight, q(0)).ground_row);
  for (const float y : {0.25f * ground, 0.5f * ground, ground - 20})
    EXPECT_EQ(pixel_at(image, {0.5f * kFrameWidth, y}), rgb_of(render::kFrameBackground)) << y;
}

// A push on the torso's CoM: an arrow of kPushScale per body weight ending at the CoM, in
// the push's colour along its shaft and at its head; none for a zero force or no push column.
TEST(Frame, PushIsAnArrowEndingAtTheTorsosCentreOfMass) {
  const model::VectorQ q = pose();
  const model::Robot robot = model::Robot::table2();
  const model::Vector2 f(120, -40);  // N: forward and down, the arrow comes from behind above
  const model::Vector2 tail = kinematics(q).torso_cm - (render::kPushScale / robot.weight()) * f;
  const render::Camera cam = render::follow_camera(kFrameWidth, kFrameHeight, q(0));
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
  const sim::Ground stair({model::Vector2(-2, 0), model::Vector2(0.5, 0), model::Vector2(0.5, 0.3),
                           model::Vector2(3, 0.3)});
  const model::VectorQ q = pose();  // hip at x = 0.3
  const render::Camera cam = render::follow_camera(kFrameWidth, kFrameHeight, q(0), stair);
  EXPECT_NEAR(cam.base_y, 0.3 * (1.3 - 0.5) / 2.0, 1e-15);  // 0.8 m of the 2 m at 0.3 m
  const model::Robot robot = model::Robot::table2();
  render::Renderer renderer(kFrameWidth, kFrameHeight);
  render::FrameInput in;
  in.robot = &robot;
  in.ground = &stair;
  in.point.q = q;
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
  // The flat floor's camera is the one without a ground.
  EXPECT_EQ(render::follow_camera(kFrameWidth, kFrameHeight, q(0), sim::Ground()).base_y, 0.0);
}

}  // namespace
}  // namespace biped9
