# A small batch through the full ROS stack (README, "Batches"): the four online algorithms and two offline
# planners, in the kinematic stand-ins and in the Bullet simulator, on two 6x6 thesis maps: 24 runs.
#   scripts/batch config/experiments/small_maps.yaml
name: small_maps
maps: [maps/omega1_6x6.txt, maps/omega2_6x6.txt]   # relative to this file's folder, else to the package root
modes: [online:nc, online:lrta, online:ec, online:pg, offline:improved, offline:partition]
robots: [3]
min_visits: [1]
starts: [first]       # first | spread | vertex ids "0,5,17"
sim: [kinematic, bullet]
faults: [none]        # or {kill_robot: 1, at_s: 10}, {loss: 0.2} (online modes only), or both in one mapping
repetitions: 1
seed: 0
timeout_s: 600        # wall seconds per run; a run still going then is killed and recorded as timeout
memory_mb: 4096       # resident memory of a whole run; above it the run is killed (memory_limit)
