# ExploRFM (paper Sec. IV-C; Table I, B). Model metadata (stride, D, text space, tau_sim)
# travels in the model file; the values here are the deployment's.
model_path: ""              # TorchScript file of the ExploRFM contract (see README)
device: auto                # auto | cpu | cuda (cuda: fp16, as the paper on the Jetson AGX Orin)
num_threads: 2              # intra-op threads on the CPU
input_width: 0              # model input W x H [px]; 0 = the camera's (paper: 960 x 540)
input_height: 0
check_ranges: true          # refuse outputs outside [0, 1] (publish nothing rather than garbage)
cameras: [camera_left, camera_front, camera_right]   # namespaces of image_raw + camera_info
slop: 0.1                   # [s] ApproximateTime: max spread of stamps in one synchronised set; 0: ExactTime
queue_size: 3
max_stamp_ahead: 60.0       # [s] refuse images stamped further ahead of the clock (one would hold the synchroniser back for good)
rate: 1.4                   # [Hz] inference rate (paper: 1.4 Hz); <= 0: every synchronised set
fixed_frame: map            # frame of the camera poses in VisionMaps
tau_sim: -1.0               # tau_sim: S_vis = cos(F_lang, q_goal) > tau_sim; < 0: the model's calibration (paper 0.09)
tau_front: 0.6              # tau_front: frontier pixels shown in the overlay
text_encoder: table         # table (embedding table JSON) | minilm (scripts/export_minilm.py file)
text_encoder_path: ""       # the table (scripts/write_embedding_table.py) or the MiniLM file
query: ""                   # initial text query; later ones on the std_msgs/String topic 'query'
read_as_trained_names: true # a query nearer a trained name than any other trained name is, and clearly nearer to it than
                            # to the next name (ratio test, 0.8), is read as it (a closed-vocabulary head, e.g.
                            # ExploRFM-Lite: "trash bin" -> "garbage container"); no list, no effect
