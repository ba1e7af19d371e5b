# Beyond the thesis (issue 8): passage_planned.yaml with the way around the blocks closed by
# walls from the blocks to an arena boundary: the only way to the goal is the 10 m passage, so
# leader.plan's requested clearance (the formation's radius, 6.4 m) cannot be kept; the
# planner takes the widest that can, 5 m (half the passage), and the loader warns that the
# formation must squeeze.
name: passage_planned_squeeze
# No seed: the starts are explicit and the sensors exact, so nothing is random (a seed would be warned about).
# 50 Hz; 280 s: the planned path (about 78 m) at 0.4 m/s plus 80 s for the circle to settle.
sim: {dt: 0.02, duration: 280}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}   # 15° apart: ~0.8 m between rays at full range
robots:
  count: 12
  # On the circle around the leader's first point, heading along the path (+x).
  start: [[-19.0, 0.0, 0], [-19.804, 3.0, 0], [-22.0, 5.196, 0], [-25.0, 6.0, 0], [-28.0, 5.196, 0], [-30.196, 3.0, 0], [-31.0, 0.0, 0], [-30.196, -3.0, 0], [-28.0, -5.196, 0], [-25.0, -6.0, 0], [-22.0, -5.196, 0], [-19.804, -3.0, 0]]
formation:
  shape: circle
  radius: 6.0          # m: 12 m across, wider than the 10 m passage, so it must squeeze
  frame: world
  # default neighbours: the ring (each robot to the two beside it)
controller:
  type: potential
  # Faster than the flocking gains so the circle keeps up with a 0.4 m/s leader: the thesis's
  # damping then leaves a lag of k_f s / (k_vl √(1+s)) = 2.0 m while moving, none once the
  # leader stops (docs/model.md §2).
  k_vl: 0.1
  k_iv: 0.05
  k_ob: 2.0            # k_ob / d = 1 m/s² (the saturation) at 2 m from a wall
  k_f: 0.6
  rotate_obstacle_force: true
  saturation: 1.0      # m/s², norm-preserving
leader:
  plan: {start: [-25, 0], goal: [50, 12], clearance: formation}
  speed: 0.4
obstacles:
  # Two 20 m × 8 m blocks leave a passage 10 m wide and 20 m long (x in [0, 20]).
  - name: upper
    box: {center: [10, 9], size: [20, 8]}
  - name: lower
    box: {center: [10, -9], size: [20, 8]}
  # An arena 110 m × 60 m, and walls from each block's west face to the arena boundary.
  - name: arena
    wall: {points: [[-45, -30], [65, -30], [65, 30], [-45, 30]], closed: true}
  - name: upper_fence
    wall: {points: [[0, 13], [0, 30]]}
  - name: lower_fence
    wall: {points: [[0, -13], [0, -30]]}
output:
  trajectory_every: 10
  convergence_tolerance: 0.1
  # The README's main command adds --frames --video: 4× real time at 30 frames/s, a 70 s video.
  fps: 30
  speedup: 4
  size: [1280, 720]
  trail: 20
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
