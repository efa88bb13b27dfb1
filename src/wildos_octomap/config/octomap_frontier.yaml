# Dense baseline: OctoMap frontier exploration (wildos_octomap/OctomapFrontierPlanner).
planner_plugin: wildos_octomap/OctomapFrontierPlanner
cloud_topic: lidar/points  # PointCloud2, any frame tf2 knows (resolved in the stack's namespace)
# Returns with these values in the cloud's float field "label" are untraversable
# ground (the simulator's LiDAR labels water 7, bush 8, and 17 the ground beyond the
# world's extent, where the world ends): marked as obstacles.
# The WildOS stack knows the same through its traversability local map; [] makes
# the baseline purely geometric (it then drives into ponds and bushes).
untraversable_labels: [7, 8, 17]
# OcTree
resolution: 0.1           # [m] like the local map
max_range: 20.0           # [m] beams are inserted up to here (the LiDAR sees 50 m)
max_point_z: 2.5          # [m] higher returns are dropped (canopy, roofs)
prob_hit: 0.7
prob_miss: 0.4
# Ground layer (README: frontier definition); the worlds are flat at z_g
ground_z: 0.0             # z_g [m]
free_min_height: 0.15     # [m] free band above z_g: a column with a known free voxel here is traversable
free_max_height: 0.55     # [m] (under the LiDAR at 0.6 m)
obstacle_min_height: 0.15  # [m] obstacle band
obstacle_max_height: 1.0   # [m] the robot's height
# Frontier clusters and their choice: J = w_travel d_travel + w_goal ||v - goal||
min_cluster_size: 8       # [voxels]
cluster_split_size: 5.0   # [m] tiles that split long frontiers
w_travel: 1.0
w_goal: 1.0
keep_radius: 1.5          # [m] commitment: the previous target is kept ...
switch_margin: 5.0        # [m] ... unless another is cheaper by this much (no oscillation)
# 2D planning on the projected grid
clearance: 0.45           # [m] half-width 0.25 + the local planner's safety margin 0.15 + 0.05
start_radius: 0.8         # [m] unknown cells under the robot count as free
window_radius: 30.0       # [m] planning window around the robot
max_window_radius: 120.0  # [m] doubled up to this when no cluster is reachable
goal_radius: 3.0          # [m] a reachable cell this close to the goal is the goal
d_local: 5.0              # d_local [m]: local goal along the path
d_reach: 0.5              # d_reach [m]
marker_period: 1.0        # [s] wall clock between rviz updates
max_marker_voxels: 200000
octomap_file: wildos_octomap.bt  # ~save_octomap writes here (relative: ROS_HOME)
# Blacklisting (PlannerNodelet)
progress_timeout: 20.0    # [s] without progress_distance of robot motion
progress_distance: 1.0    # [m]
blacklist_radius: 5.0     # [m] frontier voxels this close to a failed target are skipped
max_planning_time: 0.5    # [s]
max_goal_distance: 10000.0
