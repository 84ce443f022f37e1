# Sourced by the DDS test scripts: Cyclone on loopback only, a domain id of this run's own,
# a fresh $work.
# The domain id is claimed with a lock held until the script exits: two DDS tests in one
# domain see each other's samples, and since stamps start at a whole second (DdsExchange's
# epoch), two simulations started in the same second publish the same stamps with other
# values (CI once failed dds.fastdds_interop so: 236 samples, 154 stamps, 14 different).
# A PID-derived id alone collided one time in 200 per pair of concurrent tests.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export CYCLONEDDS_URI="file://$here/host/dds/cyclonedds_loopback.xml"
claim_domain() {
  local lock_dir=${TMPDIR:-/tmp} first=$(( $$ % 200 )) i id
  if [[ ! -d $lock_dir || ! -w $lock_dir ]]; then
    echo "loopback_env.sh: no writable directory for the DDS domain locks: $lock_dir" >&2
    exit 1
  fi
  for (( i = 0; i < 200; ++i )); do
    id=$(( (first + i) % 200 + 1 ))
    exec {domain_lock_fd}>>"$lock_dir/rtplan-dds-domain-$id.lock"
    if flock -n "$domain_lock_fd"; then
      export ROS_DOMAIN_ID=$id
      return 0
    fi
    exec {domain_lock_fd}>&-
  done
  echo "loopback_env.sh: all DDS domains 1..200 are in use by other tests (locks in $lock_dir)" >&2
  exit 1
}
claim_domain
rm -rf "$work" && mkdir -p "$work"
