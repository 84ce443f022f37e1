# rtplan_msgs/Diagnostics: generated from host/dds/idl/rtplan_msgs.idl by ros/generate_msgs.py.
# One planning cycle's diagnostics (stamp = the ego state's).

std_msgs/Header header
int8 status  # rtplan::PlanStatus; see status_name
string<=31 status_name
string<=127 message  # the reason for an error, a rejected input or a fallback
uint64 cycle  # cycles since the node started
float64 cycle_time_us  # plan() wall time [us]
uint32 candidates
uint32 feasible
uint32[13] rejected  # per rtplan::RejectReason, index 0 (None) unused
bool stale_state  # the ego state is older than the stale timeout
uint32 rejected_inputs  # malformed messages since the node started
uint64 reference_id  # digest of the reference path the node plans on (0: none yet)
