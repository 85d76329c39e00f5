# Motion: kinematics, collision checking, planning and timing. SI units
# (metres, radians, seconds).
robot:
  root_body: base             # every geom below it is the robot's
  arm_joints: [arm_1, arm_2, arm_3, arm_4, arm_5, arm_6, arm_7]
  base_joints: [base_x, base_y, base_yaw]
  hand_site: grasp_site       # the point between the finger pads
  rest_posture: [0.0, -1.5, 0.0, 2.1, 0.0, 1.3, 0.0]  # hand 0.35 m ahead at 0.94 m, pointing down

ik:
  max_iterations: 150
  damping: 0.05               # damped least squares: lambda
  position_tolerance: 0.003
  orientation_tolerance: 0.03 # radians
  restarts: 8                 # random seeds tried after the given one
  posture_weight: 0.02        # null-space pull towards the rest posture

planning:
  planner: RRTConnect         # RRTConnect | RRT | PRM | KPIECE1 | BKPIECE1 | LBKPIECE1
  max_checks: 40000           # validity checks per motion (about 1 s): a search ends at the same point on any machine
  timeout: 5.0                # seconds per motion, should the checks be slow
  resolution: 0.01            # validity checking while planning, a fraction of the state space's extent
  path_check_step: 0.01       # a solution is then checked every 0.01 rad (7 mm at the hand, under the
                              # margin) and replanned at half the resolution if it clips anything
  simplify: true              # shortcutting and smoothing of the solution
  collision_margin: 0.01      # robot geoms are inflated by this much, more than a check step moves them

limits:
  max_velocity: 1.0           # rad/s per arm joint
  max_acceleration: 2.0       # rad/s^2
  base_velocity: 0.5          # m/s and rad/s
  base_acceleration: 1.0

look:                         # the closer look with the head camera (re-observation)
  head_joints: [head_pan, head_tilt]
  camera: head_camera
  side_pan: 1.2               # rad the head turns off the base's heading: the arm, ahead, stays out of view
  max_tilt: 1.1               # rad below the horizontal: steeper, the image sees the base; low targets are looked at from farther
  headings: 12                # directions around the target a stand is sought from, nearest the robot first
  occluder_groups: [0]        # geom groups that can hide the target from the camera: the robot and the map (objects are group 1)
  sight_margin: 0.05          # m: a line of sight hitting one of them this much short of the target is blocked
  attempts: 4                 # stands driven to before the look fails
  head_velocity: 1.0          # rad/s
  head_acceleration: 2.0      # rad/s^2
