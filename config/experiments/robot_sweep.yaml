# Completion time and energy against the number of robots (issue 13, item 4): Node Counting online and the
# default offline planner on the bundled city map, 1 to 8 quads in the Bullet simulator, 3 seeds each.
#   scripts/batch config/experiments/robot_sweep.yaml && scripts/plot_batch.py build/batch/robot_sweep/results.csv
name: robot_sweep
maps: [maps/city_20x20.txt]
modes: [online:nc, offline]
robots: [1, 2, 4, 6, 8]
sim: [bullet]
repetitions: 3
timeout_s: 900
launch_args: {timeout: 3000}
