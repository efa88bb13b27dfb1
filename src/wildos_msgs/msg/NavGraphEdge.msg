# An undirected, collision-free edge (v_source, v_target) of the navigation graph.
uint32 source
uint32 target
float32 cost   # [m] length weighted by the inverse traversability along the edge
