# The LRN baseline (paper Sec. V; as the WildOS authors re-implemented it,
# REFERENCE-NOTES.md): memoryless heading choice from the visual frontier maps.
planner_plugin: wildos_planner/LrnPlanner
lrn_bins: 72               # 5 degree yaw bins
frontier_threshold: 0.7    # F_vis above this is frontier heat
opening_kernel: 0.021      # opening of the heat mask, fraction of the image width (20 px at 960)
projection_distance: 5.0   # [m] fixed back-projection depth
uniform_blend: 0.1         # weight of the uniform histogram
ema_alpha: 0.1             # low-pass filter of the histograms
goal_sigma_deg: 90.0       # Gaussian around the goal heading
previous_sigma_deg: 110.0  # Gaussian around the previously chosen heading
d_local: 5.0               # [m] the goal ahead
lrn_goal_radius: 6.0       # [m] nearer than this the goal itself is sent
d_reach: 0.5               # [m]
# PlannerNodelet (blacklisting does not apply: LRN has no frontier nodes)
progress_timeout: 20.0
progress_distance: 1.0
blacklist_radius: 5.0
max_planning_time: 0.5
max_goal_distance: 10000.0
