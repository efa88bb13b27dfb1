# One camera's vision maps (paper Sec. IV-C): what the vision foundation model (ExploRFM)
# or the simulator's oracle says about one image. Image size = camera_info width x height.
sensor_msgs/CameraInfo camera_info   # intrinsics (K) and the optical frame's name
geometry_msgs/Pose camera_pose       # the optical frame (REP 103: z forward, x right, y down)
                                     # in the VisionMaps header's frame at its stamp
sensor_msgs/Image traversability     # T_vis, 32FC1 in [0, 1]
sensor_msgs/Image frontiers          # F_vis, 32FC1 in [0, 1]
sensor_msgs/Image object_mask        # S_vis, mono8 (255 = object), empty when no query is set
