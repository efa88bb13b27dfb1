# The vision maps of all cameras taken at one instant (three in WildOS), consumed by the
# frontier scorer (Algorithm 8) and the goal triangulation (Algorithms 6-7).
std_msgs/Header header               # stamp: the images'; frame_id: the fixed frame of the poses
CameraVisionMaps[] cameras
string query                         # the text query the object masks answer ("" = none)
