#pragma once
// Plain scene snapshot the renderer draws (GitHub issue 4).
//
// render/ knows nothing of Box2D or core/: the runner copies what it wants drawn into a
// Scene once per frame. All lengths are world metres, angles radians (counter-clockwise
// from world +x), times seconds. World +y points up in the picture.

#include <string>
#include <utility>
#include <vector>

namespace formsim::render {

/// A world point [m].
struct Point {
  double x = 0;  ///< [m]
  double y = 0;  ///< [m]
};

/// Linear RGBA colour, each channel in [0, 1].
struct Color {
  float r, g, b;
  float a = 1.0f;  ///< opacity in [0, 1]; 1 = opaque
};

/// A polygonal obstacle or a wall.
struct SceneObstacle {
  /// Vertices [m], either orientation; a simple (non-self-intersecting) polygon when
  /// closed_solid, any polyline (>= 2 points) otherwise.
  std::vector<Point> outline;
  /// true: filled polygon with an outline; false: open wall polyline drawn as a thick line.
  bool closed_solid = true;
};

/// A circular obstacle.
struct SceneCircle {
  Point center;       ///< [m]
  double radius = 1;  ///< [m], > 0 (non-positive radii are not drawn)
};

/// One robot (docs/model.md §1).
struct SceneRobot {
  Point p_WA;           ///< axle centre q [m]
  double theta = 0;     ///< heading [rad], from world +x, counter-clockwise
  double radius = 0.4;  ///< chassis radius [m], > 0 (non-positive radii are not drawn)
  Point p_WH;           ///< handle point h = q + L (cos θ, sin θ) [m]
  int group = 0;        ///< colour index (formation/group), any int; palette::robot(group)
  bool colliding = false;  ///< drawn with a red halo and a red outline
};

/// Everything one frame shows. Vectors may be empty; nothing is required.
struct Scene {
  std::string title;  ///< scenario name (UTF-8), shown top-left before the time
  double time = 0;    ///< simulated time [s], shown as "t = 12.34 s"
  std::vector<SceneObstacle> polygons;
  std::vector<SceneCircle> circles;
  std::vector<SceneRobot> robots;
  bool has_leader = false;        ///< draw the virtual leader marker at `leader`
  Point leader;                   ///< virtual leader position q_VL [m]
  std::vector<Point> leader_path; ///< the leader's path [m], drawn as a thin line
  /// Formation neighbour links (i, j), indices into robots, drawn handle to handle.
  /// Out-of-range indices are ignored.
  std::vector<std::pair<int, int>> links;
  /// Per robot (same index as robots), oldest point first; drawn fading out toward the
  /// oldest end in the robot's group colour.
  std::vector<std::vector<Point>> trails;
  /// Optional sensor rays (from, to) [m]; drawn only with RenderOptions::show_rays.
  std::vector<std::pair<Point, Point>> rays;
  std::vector<Point> sensed_points;     ///< optional sensed obstacle points [m], small dots
  std::vector<Point> collision_marks;   ///< where collisions happened [m], red marks
  std::vector<Point> formation_places;  ///< optional q_VL + o_i [m], small crosses
};

/// Where the camera looks and how far it is zoomed. The scale is the same along x and y
/// (aspect ratio preserved).
struct CameraView {
  Point center;                  ///< world point at the picture's centre [m]
  double meters_per_pixel = 0.05;  ///< [m/pixel] of the output image, > 0
};

/// Camera that shows everything in the scene: obstacles, circles, leader and its path,
/// robots (with their radius), handle points, trails, formation places and collision
/// marks (not rays or sensed points, which may reach far). The bounding box of these is
/// centred and scaled so it fits inside the picture minus margin_fraction of the width
/// (left and right) and of the height (top and bottom).
/// width, height: picture size [pixels], > 0. margin_fraction: in [0, 0.45].
/// An empty scene gives a 10 m wide view around the origin; a scene that is a single
/// point gets a view at least 2 m across. Throws std::invalid_argument on bad arguments.
CameraView fitCamera(const Scene& s, int width, int height, double margin_fraction = 0.06);

}  // namespace formsim::render
