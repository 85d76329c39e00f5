# The symbolic planner (grab_tamp_plan and the astar_planner node).
# A* with LM-cut returns shortest plans (unit action costs); "gbfs" with "ff"
# is the fast satisficing alternative.
search: astar          # astar | gbfs
heuristic: lmcut       # blind | hmax | lmcut (admissible) | ff (gbfs only)
pruning: stubborn_sets # stubborn_sets (partial-order reduction, keeps A* optimal) | none
pruning_min_ratio: 0.2 # after pruning_check_after expansions, pruning stops if it removed
pruning_check_after: 1000  # less than this share of the successors
time_limit: 30.0       # seconds; 0: no limit
max_expansions: 0      # 0: no limit
