# Vanilla GraphNav (the paper's baseline): the WildOS planner with a constant frontier factor.
planner_plugin: wildos_planner/ScoredGraphPlanner
alpha: 20.0             # alpha: z(s) = 1 - alpha log(s + epsilon)
epsilon: 0.001          # 0 = the authors' (a zero score is an infinite cost)
N_bins: 16              # N_bins: heading bins of a frontier's score
s_def: 0.3              # s_def: score of a frontier never seen by a camera
d_local: 5.0            # d_local [m]: local goal along the path
goal_radius: 3.0        # [m] nodes this close to the goal join it directly ...
goal_join_clearance: 1.0  # [m] ... if it lies within their explored radius plus this
d_reach: 0.5            # d_reach [m]: goal reached
max_start_distance: 10.0  # [m] the robot must be this close to some node
coarse_cell_size: 1.0   # [m] cells of the unexplored grid for d~
coarse_margin: 10.0     # [m] around the graph
commitment: true        # hold the chosen frontier against oscillation (measured: docs/RESULTS.md)
commitment_cost_ratio: 1.2
commitment_radius: 10.0 # [m] a frontier this near the held one inherits its commitment (authors' hold: 10 m)
commitment_grace_plans: 8   # plans (~1.6 s at 5 Hz) on the last path while the next frontier near the held one appears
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
constant_z: 2.0         # z(s) = 2 for every frontier: no vision
