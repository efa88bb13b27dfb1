# WildOS planner (paper Sec. IV-F, Algorithm 9; Table "WildOS System Parameters", E).
planner_plugin: wildos_planner/ScoredGraphPlanner
scored_graph: true       # plan on scored_nav_graph (the ScoringNodelet's output)
alpha: 20.0             # alpha: z(s) = 1 - alpha log(s + epsilon)
epsilon: 0.001          # 0 = the authors' (a zero score is an infinite cost)
N_bins: 16              # N_bins: heading bins of a frontier's score
s_def: 0.3              # s_def: score of a frontier never seen by a camera
d_local: 5.0            # d_local [m]: local goal along the path
goal_radius: 3.0        # [m] nodes this close to the goal join it directly ...
goal_join_clearance: 1.0  # [m] ... if it lies within their explored radius plus this
d_reach: 0.5            # d_reach [m]: goal reached
max_start_distance: 10.0  # [m] the robot must be this close to some node
bin_lookahead: 10.0     # [m] a frontier's score bin: the heading 10 m along its way to the goal (d~'s), not the straight one (0: Algorithm 9)
score_horizon: 10.0     # [m] (H) z(s) weighs d~ this far: exit cost w d~ + (z - 1) min(d~, H) (0: z d~, Algorithm 9)
distance_weight: 2.0    # (w) d~'s own weight in the exit cost, as Vanilla GraphNav's z = 2 (1 with H = 0: Algorithm 9)
start_radius: 2.0       # [m] nodes this near the robot start the search too (the way out does not flip with the nearest node)
coarse_cell_size: 1.0   # [m] cells of the unexplored grid for d~
coarse_margin: 10.0     # [m] around the graph
commitment: true        # hold the chosen frontier against oscillation (measured: docs/RESULTS.md)
commitment_cost_ratio: 1.2
commitment_radius: 10.0 # [m] a frontier this near the held one inherits its commitment (authors' hold: 10 m)
commitment_grace_plans: 8   # plans (~1.6 s at 5 Hz) on the last path while the next frontier near the held one appears
# Long-range visual traversability (PlannerNodelet's VisualCostLayer; beyond the paper): T_vis of
# the cameras projected onto flat ground beyond the local map, fused over frames; d~ never passes
# what it marks untraversable with confidence. rviz: visual_cost (OccupancyGrid).
visual_layer: true
visual_cameras: true     # T_vis of the cameras (vision_maps) ...
visual_lidar: true       # ... and the obstacles of the LiDAR's local map (local_map), which stay in d~ once seen
obstacle_threshold: 0.5  # as the navigation graph: a known cell below this traversability is an obstacle
visual_r_min: 8.0        # [m] nearer, the local map knows better
visual_r_max: 80.0       # [m] farther, flat ground stops holding
visual_stride: 4         # [px] one sample per 4 x 4 pixel block
visual_tau_block: 0.5    # a cell's mean T_vis below this is evidence of "untraversable"
visual_occlusion: true   # a run of untraversable pixels up to the horizon (a wall, a tree) counts at its base only
# Blacklisting (PlannerNodelet)
progress_timeout: 20.0  # [s] without progress_distance of robot motion
progress_distance: 1.0  # [m]
blacklist_radius: 5.0   # [m] frontier nodes this close to a failed one go too
max_planning_time: 0.5  # [s]
max_goal_distance: 10000.0  # [m] a farther goal is refused (wrong frame or unit)
# Goals given up (PlannerNodelet's GoalSupervisor; not in the paper)
goal_progress_timeout: 30.0  # [s] an estimate neither closed in on nor nearer along the plan: given up
goal_reach_radius: 2.0       # [m] an estimate this close is where the robot stands ...
goal_dwell_timeout: 15.0     # [s] ... and this long there without success: given up
goal_reject_radius: 5.0      # [m] estimates this close to a given-up one are ignored
search_around_g0: true       # g0 reached without the object: explore the frontiers around it
search_start_radius: 25.0    # [m] g0 out of reach from this near starts that search too
