# rtplan_msgs/Goal: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# Per-cycle goal of the planner (stamp = the ego state's it belongs to).

std_msgs/Header header
float64 desired_speed_mps  # v_des [m/s]; negative: the node's configured value
float64 lateral_target_m  # d_target [m]
float64 target_s_m  # arrival target arc length [m]; negative: none
float64 target_t_lo_s  # arrival window from the cycle start [s]
float64 target_t_hi_s
float64 target_v_mps  # arrival speed [m/s]
# The goal region (rtplan::GoalRegion; no slices: none). With it the planner adds
# J_goal and, with pursuit on, derives speed, lateral and arrival target from it; the
# fields above are what it drives with away from the goal.
GoalSlice[<=128] goal_slices  # slice k at arc length goal_s0_m + k goal_ds_m
float64 goal_s0_m
float64 goal_ds_m
bool goal_has_time  # false: any time counts
float64 goal_t_lo_s  # time window from the stamp [s]
float64 goal_t_hi_s
float64 goal_v_lo_mps  # speed interval [m/s]
float64 goal_v_hi_mps
bool goal_has_heading
float64 goal_heading_lo_rad  # heading interval [rad]
float64 goal_heading_hi_rad
# This cycle's traffic rules along the path (rtplan::TrafficRules; docs/traffic_rules.md):
# limits sorted by s_lo_m, no two holding at one point (stretch and band); lines with
# their closed windows (a line closed twice is given twice). Empty: no rules.
SpeedLimit[<=32] speed_limits
StopLine[<=16] stop_lines
