# rtplan_msgs/ReferencePath: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# The reference path and road boundaries the planner initialises on, with the settings
# that belong to it (a negative value keeps the node's configured one).

std_msgs/Header header
geometry_msgs/Point[] centre_line  # [m], z ignored
geometry_msgs/Point[] left_bound  # [m], empty: no road check; NaN x and y separate pieces
geometry_msgs/Point[] right_bound  # [m]
float64 time_step_s  # horizon step [s]
float64 sampling_v_max_mps  # highest sampled end speed [m/s]
float64 resample_step_m  # reference resampling step [m]
float64 smoothing_length_m  # reference smoothing window [m]
float64 projection_width_m  # half width of the projection tube [m]
float64 kappa_max_rpm  # curvature bound of the prepared path [1/m]
uint8 keep_curves  # 0 plain filter, 1 curve-keeping filter, 255 node's value
