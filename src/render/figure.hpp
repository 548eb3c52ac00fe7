// One frame of a gait: the stick figure of the model's kinematics, the ground with its scale,
// the centre of mass, the contact wrenches, a push on the torso and the footprints of past
// stances.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/color.hpp"
#include "render/painter.hpp"
#include "render/trajectory.hpp"
#include "sim/ground.hpp"

namespace biped9::render {

// Σ0 (m) to pixels: x to the right, y up, at a fixed scale.
struct Camera {
  double center_x = 0;      // m: the world x at the image's horizontal centre
  double ground_row = 0;    // pixels: the image row of y = base_y
  double pixels_per_m = 1;  // scale
  int width = 0;            // pixels
  double base_y = 0;        // m: the world y at ground_row

  Vec2 to_pixels(const model::Vector2& p) const {
    return Vec2(static_cast<float>(0.5 * width + (p.x() - center_x) * pixels_per_m),
                static_cast<float>(ground_row - (p.y() - base_y) * pixels_per_m));
  }
};

// The frames' camera: centred on the hip's x, the ground's mean height over hip_x ± 1 m at
// 82 % of the height (following the robot up and down a profile; y = 0 on the flat floor),
// and height / 2.2 pixels per metre (the standing robot, 1.58 m, fills 72 % of the height).
Camera follow_camera(int width, int height, double hip_x, const sim::Ground& ground = {});

// The colours of a frame, for drawing and for the tests that read pixels back.
inline constexpr Color kFrameBackground = Color::rgb8(0xfa, 0xfa, 0xf7);
inline constexpr Color kGroundFill = Color::rgb8(0xef, 0xec, 0xe6);
inline constexpr Color kGroundLine = Color::rgb8(0x5a, 0x56, 0x4e);  // its surface, in plots too
inline constexpr Color kTorsoColor = Color::rgb8(0x3d, 0x42, 0x50);
inline constexpr std::array<Color, 2> kLegColors = {Color::rgb8(0x2f, 0x6d, 0xb5),
                                                    Color::rgb8(0xe0, 0x7b, 0x22)};
inline constexpr Color kJointColor = Color::rgb8(0xff, 0xff, 0xff);
inline constexpr Color kGhostColor = Color::rgb8(0x8e, 0x44, 0xad, 0.45f);
inline constexpr Color kPushColor = Color::rgb8(0xc0, 0x22, 0x2b);
inline constexpr Color kInkColor = Color::rgb8(0x2b, 0x2b, 0x2b);    // text, outlines
inline constexpr Color kMutedColor = Color::rgb8(0x77, 0x74, 0x6d);  // secondary text, scales

// A push f on the torso's CoM is drawn as an arrow ending there, its length kPushScale |f| / (M g)
// (m in Σ0): ten times the contact forces' scale, so that pushes of a few percent of the weight
// show.
inline constexpr double kPushScale = 5.5;  // m per body weight

// A footprint left by a stance: where the foot lay at touchdown.
struct Footprint {
  int leg = 0;
  double t = 0;              // s, touchdown
  model::Vector2 heel, toe;  // m, Σ0: the ankle and the toe
};
// The footprints of every stance of the trajectory (none without a phase column).
std::vector<Footprint> footprints(const model::Robot& robot, const Trajectory& trajectory);

struct FrameInput {
  const model::Robot* robot = nullptr;
  TrajectoryPoint point;  // the trajectory at the frame's time: the robot drawn and its forces
  const std::vector<Footprint>* footprints = nullptr;  // drawn when t ≥ their touchdown
  std::optional<TrajectoryPoint> ghost;  // a second trajectory, drawn translucent on top
  std::string ghost_label;               // its name in the legend
  const sim::Ground* ground = nullptr;   // drawn filled; nullptr: the flat floor
  // A push acts somewhere in the animation: the legend is laid out with its entry in every
  // frame (its row last, drawn while the push acts), so that it does not move when one starts.
  bool legend_push = false;
};

// Records the frame into `painter` for an image of `width` × `height` pixels; sizes of lines
// and text scale with the height (reference 720). The camera is follow_camera at the hip.
void draw_frame(Painter& painter, int width, int height, const FrameInput& input);

}  // namespace biped9::render
