# Goal triangulation (paper Sec. IV-D, Algorithms 6-7; Table "WildOS System Parameters", C),
# the authors' values; names as in the paper where it names them.
N_p: 1000                # N_p: particles per view (Algorithm 6)
d_min: 1.0               # d_min [m]: particle depth ~ U[d_min, d_max]
d_max: 100.0             # d_max [m]
epsilon: 0.001           # epsilon [m] of the weight 1 / (d_ik + epsilon) (Algorithm 7)
min_view_distance: 1.0   # [m] a new view only after the camera moved this far (authors: 1 m)
max_views: 350           # the oldest view is dropped beyond this (authors: 350)
min_lidar_points: 150    # LiDAR points in the mask for a LiDAR fix (authors: 150)
estimator: robust        # robust (ray intersection, Tukey on the angle) | paper (Algorithm 7's weighted mean)
outlier_angle: 0.052     # [rad] robust only: a ray missing the estimate by more has no influence
angular_noise: 0.0087    # [rad] robust only: bearing noise of a mask centroid, the covariance's floor
max_hypotheses: 300      # robust only: ray pairs MSAC tries
seed: 0                  # particle sampling

# When a goal is published. The planner drives to the first goal it gets, so one false
# mask must not be enough: with the robust estimator a stray ray is an outlier as soon
# as two others agree, and 3 inlier views need at least two consistent rays besides any
# one wrong view. At 1.4 Hz vision and a view per metre that is ~3 m of driving.
min_inlier_views: 3      # robust: inlier rays; paper: kept views
# Nor is a goal whose depth the rays do not fix yet (a short baseline): the robust
# estimator's largest standard deviation must be below this fraction of its range, else
# the planner keeps g0. 0.5: on far_object.yaml the first goal is then ~10 % of the range
# off instead of ~25 %, a few metres of driving later. 0 disables; not used by `paper`.
max_spread_fraction: 0.5
lidar_fix_window: 5      # inside LiDAR range: the latest fixes (one per vision map) ...
min_lidar_fixes: 3       # ... of which this many must agree, for the same reason
lidar_fix_agreement: 2.0 # [m] fixes this close agree (the object's facing surface moves with the robot)
lidar_sigma_floor: 0.3   # [m] least standard deviation of the LiDAR goal's spread

# Confirmation up close. A mask on the wrong thing (a learned model's false positive) gives
# a consistent goal too; the robot would drive there and wait forever. Well inside LiDAR
# range the real object is unmistakable, so when cameras view the goal from
# confirm_min_range..confirm_range and see no object mask on confirm_misses vision maps in
# a row (once the robot stopped closing in, see approach_progress), the goal is forgotten
# (a reset: "none" on goal_estimate/source, the planner plans on g0 again) and no goal
# within reject_radius of it is published again until the query changes or ~reset. A mask there, or a LiDAR fix near it, restarts the count.
confirm_min_range: 2.0   # [m] closer, the object may fill or leave the image
confirm_range: 8.0       # [m] farther, a missing mask proves little
confirm_misses: 4        # consecutive vision maps; 0 disables the confirmation
reject_radius: 5.0       # [m] on the ground plane
# A goal the LiDAR localised (masked points on a solid thing) is forgotten for missing masks
# too. False from 2026-12-20, when the default model's masks faded up close on the real object
# (6 of 42 rejections were LiDAR goals, all 6 the object); the model of 2026-12-21 (night) holds
# them up close, and a LiDAR fix on a false mask (a fence, a container) then held the robot
# until the stuck timeout. False keeps every LiDAR goal.
confirm_lidar_goals: true
footprint_radius: 0.3    # [m] a goal this close to the cameras' mean position is under the robot: its views are forgotten (the place is not rejected)
# A vision map in which the robot is approach_progress closer to the goal than ever before counts
# no miss: the default model's masks of the orange flag faded at 2-8 m while the robot drove up to
# it, and the flag was forgotten 0.1-0.8 m from where it stood. Misses count once the robot stopped
# closing in (it reached the goal, or cannot get nearer). 0 turns the hold off.
approach_progress: 0.2   # [m] on the ground plane

# Inputs
fixed_frame: map         # the VisionMaps poses' frame; the LiDAR cloud is transformed into it
mask_threshold: 128      # object mask pixels >= this are the object (255 = object)
log_period: 5.0          # [s] a refused input's line repeats at most this often, per kind (wall time)
max_cloud_age: 0.5       # [s] a cloud further than this from the vision maps' stamp is not used

# Display
display_particles: 20000 # at most this many particles in goal_estimate/particles
marker_diameter: 1.0     # [m] the cyan sphere

# Which estimates may become the goal (EstimateGate; not in the paper). Triangulation once
# published goals 1.2 m under the ground and 24.6 m in the air from 3 inlier views, and a
# mask on something beside the start pulled the robot 150 m back across the map.
camera_height: 0.7        # [m] the cameras above the ground (the ground's height is the cameras' less this)
min_goal_height: -0.5     # [m] above the ground: a lower estimate is underground
max_goal_height: 5.0      # [m] a higher one is in the air (the objects stand on the ground)
max_goal_range: 100.0     # [m] farther from the latest view is beyond d_max: near-parallel rays of a look-alike
min_parallax_deg: 3.0     # its inlier views must see it this far apart: driving straight at it gives no depth
parallax_full_deg: 10.0   # parallax at which the evidence stops growing
lidar_evidence_weight: 3.0  # a LiDAR fix counts as this many inlier views
same_goal_radius: 5.0     # [m] an estimate this close to the published goal updates it
switch_margin: 2.0        # a goal elsewhere needs this times the published goal's evidence
prior_radius: 30.0        # [m] a first estimate farther than this from g0 ...
prior_evidence: 6.0       # ... needs this much evidence (inlier views at full parallax); 0: off
