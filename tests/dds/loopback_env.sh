# Sourced by the DDS test scripts: Cyclone on loopback only, a domain id of this run's own
# (derived from the script's PID, so that parallel runs do not cross), a fresh $work.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export CYCLONEDDS_URI="file://$here/host/dds/cyclonedds_loopback.xml"
export ROS_DOMAIN_ID=$(( ($$ % 200) + 1 ))
rm -rf "$work" && mkdir -p "$work"
