// One frame of a gait: the stick figure of the model's kinematics, the ground with its scale,
// the centre of mass, the contact wrenches, a push on the torso and the footprints of past
// stances.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/ground.hpp"
#include "model/robot.hpp"
#include "render/color.hpp"
#include "render/painter.hpp"
#include "render/trajectory.hpp"

namespace biped9::render {

// Σ0 (m) to pixels: x to the right, y up, at a fixed scale.
struct Camera {
  double center_x = 0;       // m: the world x at column center_column
  double base_row = 0;       // pixels: the image row of y = base_y
  double pixels_per_m = 1;   // scale
  int width = 0;             // pixels
  double base_y = 0;         // m: a world y (the figure's lowest), at base_row
  double center_column = 0;  // pixels

  Vec2 to_pixels(const model::Vector2& p) const {
    return Vec2(static_cast<float>(center_column + (p.x() - center_x) * pixels_per_m),
                static_cast<float>(base_row - (p.y() - base_y) * pixels_per_m));
  }
  double left_x() const { return center_x - center_column / pixels_per_m; }  // m, column 0
  double right_x() const { return center_x + (width - center_column) / pixels_per_m; }
};

// The colours of a frame, for drawing and for the tests that read pixels back.
inline constexpr Color kFrameBackground = Color::rgb8(0xfa, 0xfa, 0xf7);
inline constexpr Color kGroundFill = Color::rgb8(0xef, 0xec, 0xe6);
inline constexpr Color kGroundLine = Color::rgb8(0x5a, 0x56, 0x4e);  // its surface, in plots too
inline constexpr Color kTorsoColor = Color::rgb8(0x3d, 0x42, 0x50);
inline constexpr std::array<Color, 2> kLegColors = {Color::rgb8(0x2f, 0x6d, 0xb5),
                                                    Color::rgb8(0xe0, 0x7b, 0x22)};
inline constexpr Color kJointColor = Color::rgb8(0xff, 0xff, 0xff);
inline constexpr Color kGhostColor = Color::rgb8(0x8e, 0x44, 0xad, 0.45f);  // torso frames
// The ghost of a gait frame: opaque, drawn behind the figure, so the figure keeps its colours
// and the ghost shows this colour (its legend swatch's) wherever the two differ.
inline constexpr Color kGhostLinkColor = Color::rgb8(0xc3, 0x9b, 0xd3);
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
  std::optional<TrajectoryPoint> ghost;   // a second trajectory, drawn behind the figure
  std::string ghost_label;                // its name in the legend
  const model::Ground* ground = nullptr;  // drawn filled; nullptr: the flat floor
  // A push acts somewhere in the animation: the legend is laid out with its entry in every
  // frame (its row last, drawn while the push acts), so that it does not move when one starts.
  bool legend_push = false;
};

// The points the figure joins with straight links, Σ0 (m): hip, torso top, the knees, ankles
// and toes, and the centre of mass. Every drawn link lies in their bounding box.
std::vector<model::Vector2> figure_points(const model::Robot& robot, const model::VectorQ& q);

// The frame's text and the robot's region, in pixels. The header (time, phase) sits top left,
// the legend top right; text is sized by text_u = max(min(height / 720, width / 1280), 0.6). The
// viewport is the largest of the regions clear of both (the band below them, the column between
// them, beside either) for a reference figure 1.0 m wide about the hip and 1.7 m tall; a legend,
// then a header, that leaves no room for it (or does not fit the image) is dropped.
struct FrameLayout {
  Rect image;               // the whole image
  float u = 1, text_u = 1;  // line widths: height / 720; text and label spacing
  bool header = false, legend = false;
  Rect header_box, legend_box;  // where each is (empty when dropped)
  Rect viewport;                // the robot's region
  double pixels_per_m = 1;      // the reference scale: the reference figure in the viewport,
                                // at most height / 2.2 (a 1.58 m robot at 72 % of the height)
};
FrameLayout frame_layout(Font& font, int width, int height, const FrameInput& input);

// The frame's camera, framing the robot: the hip's x at the viewport's centre column, the scale
// the reference one unless the figure's bounding box (plus kFrameMargin u pixels each side)
// needs a smaller one, and the ground's mean height over the hip's x ± 1 m (y = 0 on the flat
// floor) at 82 % of the viewport's height unless the box would leave the viewport, when the
// camera moves up or down just enough: the whole robot is always in view, the ground where it
// fits.
inline constexpr float kFrameMargin = 16;  // reference pixels: half the torso's width and more
Camera frame_camera(const FrameLayout& layout, int width, const std::vector<model::Vector2>& points,
                    double hip_x, const model::Ground& ground = {});
// The same for the input's figure and ground: draw_frame's camera.
Camera frame_camera(const FrameLayout& layout, const FrameInput& input);

// Records the frame into `painter` for an image of `width` × `height` pixels; sizes of lines
// scale with the height (reference 720), the text's as frame_layout says. The camera is
// frame_camera's; the ground's scale labels and the forces' magnitudes are drawn where they
// overlap no other text.
void draw_frame(Painter& painter, int width, int height, const FrameInput& input);

}  // namespace biped9::render
