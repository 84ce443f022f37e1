# The embedded capacity profile (rtplan::core_small, the Arm images, the Zephyr module):
# exactly the default configuration, 6 x 7 x 8 end states plus the arrival target's 3 x 42
# = 462 candidates x 31 points, 1 km of reference path, 8 obstacles, a goal of 128 slices (64 m at the sim's 0.5 m), 16 speed limits and 8 stop lines.
set(RTPLAN_SMALL_DEFINES RTPLAN_MAX_STEPS=30 RTPLAN_MAX_CANDIDATES=462 RTPLAN_MAX_LON_PROFILES=51
    RTPLAN_MAX_LAT_PROFILES=42 RTPLAN_MAX_TIME_SAMPLES=6 RTPLAN_MAX_LATERAL_SAMPLES=7
    RTPLAN_MAX_VELOCITY_SAMPLES=8 RTPLAN_MAX_REFERENCE_SAMPLES=1024 RTPLAN_MAX_PATH_POINTS=512 RTPLAN_MAX_OBSTACLES=8
    RTPLAN_MAX_GOAL_SLICES=128 RTPLAN_MAX_SPEED_LIMITS=16 RTPLAN_MAX_STOP_LINES=8)
